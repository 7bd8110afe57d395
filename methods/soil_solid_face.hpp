// The solid_face soil boundary (soil_boundary.hpp) applied to a pressure gradient that `policy`
// has already computed at every particle:
//  - at a fluid particle i with a surface soil neighbour g (a "face"), the gradient is taken again
//    with p_g replaced by p_i and p^_i the minimum over its other neighbours;
//  - at a face g, the fluid pairs are taken out of its own gradient (their pressures set to p^_g,
//    where a pair term vanishes), and the reaction of each fluid neighbour's mirrored pair term
//    c_ig (p_i - p^_i) is added: F_g = + V_i c_ig (p_i - p^_i), i.e. grad_g -= (V_i / V_g) term,
//    so that -dt grad_g / rho_g is the velocity change F_g dt / m_g.
// The pair term of one neighbour is read from the policy itself: with every other neighbour's
// pressure at p^_i their terms are zero (classic and directional gradients are linear in p_j -
// p^_i; the CMPS gradient also reads p^_j and p_i and is refused with this boundary). Serial: the
// faces and their fluid neighbours are a thin layer, and reactions add into shared grains.
#pragma once

#include "operators/gradient.hpp"
#include "operators/particle_cloud.hpp"

#include <span>
#include <type_traits>
#include <vector>

namespace mpslab {

// Whether a gradient policy can carry the solid face, as the policy declares it.
template <class Gradient>
constexpr bool mirrors_solid_face = Gradient::mirrors_solid_face;

template <int D, class Gradient>
void apply_solid_face(const Gradient& policy, const ParticleCloud<D>& cloud,
                      const NeighbourList<D>& list, const ReferenceValues& ref,
                      std::span<const char> face, std::span<const double> p,
                      std::type_identity_t<std::span<Vec<D>>> grad) {
  const std::size_t n = cloud.size();
  std::vector<double> p_hat(n), scratch(p.begin(), p.end());
  minimum_neighbour_pressure<D>(cloud, list, p, p_hat);
  // The faces' own gradients without their fluid pairs.
  for (std::size_t g = 0; g < n; ++g) {
    if (!face[g])
      continue;
    for (const auto& pair : list.of(g))
      if (cloud.kind[pair.j] == ParticleKind::fluid)
        scratch[pair.j] = p_hat[g];
    grad[g] = policy.template at<D>(g, list.of(g), scratch, p_hat, ref);
    for (const auto& pair : list.of(g))
      scratch[pair.j] = p[pair.j];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (cloud.kind[i] != ParticleKind::fluid)
      continue;
    const auto pairs = list.of(i);
    bool faces = false;
    double hat = p[i];
    for (const auto& pair : pairs) {
      if (!(pair.w_n > 0.0) || cloud.kind[pair.j] == ParticleKind::dummy)
        continue;
      if (face[pair.j])
        faces = true;
      else
        hat = std::min(hat, p[pair.j]);
    }
    if (!faces)
      continue;
    const double saved_hat = p_hat[i];
    p_hat[i] = hat;
    for (const auto& pair : pairs)
      if (face[pair.j])
        scratch[pair.j] = p[i];
    grad[i] = policy.template at<D>(i, pairs, scratch, p_hat, ref);
    // Each face's own pair term, the others' pressures at p^_i.
    const double V_i = cloud.diameter[i] * cloud.diameter[i];
    for (const auto& face_pair : pairs) {
      const std::size_t g = static_cast<std::size_t>(face_pair.j);
      if (!face[g] || !(face_pair.w_n > 0.0))
        continue;
      for (const auto& pair : pairs)
        scratch[pair.j] = static_cast<std::size_t>(pair.j) == g ? p[i] : hat;
      const Vec<D> term = policy.template at<D>(i, pairs, scratch, p_hat, ref);
      const double V_g = cloud.diameter[g] * cloud.diameter[g];
      grad[g] -= (V_i / V_g) * term;
    }
    for (const auto& pair : pairs)
      scratch[pair.j] = p[pair.j];
    p_hat[i] = saved_hat;
  }
}

} // namespace mpslab
