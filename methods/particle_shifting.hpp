// Particle shifting (Xu, Stansby & Laurence 2009, JCP 228:6703; Lind et al. 2012, JCP 231:1499),
// in MPS form: each fluid particle is moved, at the start of the step, down the gradient of the
// particle concentration C = n / n0,
//   grad C_i = (d / n0_i) sum_j (w_ij / |r_ij|^2) r_ij      (the classic gradient of C = 1, no p^),
//   dr_i     = -A l0^2 grad C_i,   |dr_i| <= s_max L_i,
// with the size-scaled weights at re_n (so a grain counts by its volume, as in n). Near the free
// surface the concentration drops for want of neighbours, not for disorder, so a surface particle
// and any particle with a surface neighbour keep only the part of dr_i tangential to the surface
// (Lind et al. 2012), the normal being the concentration gradient at re_lap (surface_normal).
// Walls, dummies and soil never move here; the velocity is not interpolated to the new position
// (the shift is a fraction of l0 per step).
//
// Measured (hydrostatic tank and seed comparison), A = 0.01: it does not cure the still-water
// instability of the divergence source (fluid kinetic energy 8.0e-3 J/m at 0.2 s against 4.3e-3
// without): the growing mode is rows sliding against each other (u alternating row by row, long in
// x), which leaves C unchanged to first order. On the seed comparison's non-uniform model (5 seeds)
// the front-impact failure came at 0.094-0.232 s against 0.104-0.128 s without. Off by default; an
// ablation axis.
#pragma once

#include "operators/policy_parameter.hpp"

#include "operators/free_surface.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/particle_loop.hpp"
#include "operators/reference_values.hpp"

#include <cmath>
#include <span>
#include <string_view>
#include <vector>

namespace mpslab {

struct NoShifting {
  static constexpr std::string_view name = "off";
  static constexpr std::string_view description = "particles move with their velocity only";
  static constexpr bool active = false;
};

struct FickianShifting {
  static constexpr std::string_view name = "fickian";
  static constexpr std::string_view description =
      "dr = -A l0^2 grad(n/n0) each step, tangential near the free surface (Lind et al. 2012)";
  static constexpr bool active = true;
  double coefficient = 0.01; // A
  double max_shift = 0.1;    // s_max, in the particle's diameter
  static constexpr auto parameters() {
    return std::array{
        PolicyParameter<FickianShifting>{"shifting_coefficient", &FickianShifting::coefficient, 0.0,
                                         1.0, false, "A of dr = -A l0^2 grad C"},
        PolicyParameter<FickianShifting>{"shifting_max", &FickianShifting::max_shift, 0.0, 0.5,
                                         false,
                                         "largest shift per step, in the particle diameter"}};
  }

  // Shifts the fluid particles of cloud; surface[i] flags the free surface at these positions.
  // One pass over each particle's pairs gives grad C (weights at re_n), whether a surface
  // particle is in range, and the inward surface normal, unnormalised: the concentration gradient
  // at the wider Laplacian radius, where the missing half-space outweighs the local disorder that
  // grad C at re_n measures (with grad C itself the tangential part of dr would be nothing).
  template <int D>
  void apply(ParticleCloud<D>& cloud, const NeighbourList<D>& list, const ReferenceValues& ref,
             std::span<const char> surface, double l0) const {
    const std::size_t n = cloud.size();
    std::vector<Vec<D>> shift(n, Vec<D>::Zero());
    for_each_particle(n, [&](std::size_t i) {
      if (cloud.kind[i] != ParticleKind::fluid || !(ref.n0[i] > 0.0))
        return;
      Vec<D> grad = Vec<D>::Zero(), normal = Vec<D>::Zero();
      bool near_surface = surface[i] != 0;
      for (const auto& pair : list.of(i)) {
        grad += (pair.w_n / pair.r2) * pair.r;
        normal += (pair.w_lap / pair.r2) * pair.r;
        near_surface = near_surface || (surface[pair.j] && pair.w_n > 0.0);
      }
      grad *= static_cast<double>(D) / ref.n0[i];
      Vec<D> dr = -coefficient * l0 * l0 * grad;
      const double n2 = normal.squaredNorm();
      if (near_surface && n2 > 0.0)
        dr -= (dr.dot(normal) / n2) * normal;
      const double cap = max_shift * cloud.diameter[i];
      const double length = dr.norm();
      if (length > cap)
        dr *= cap / length;
      shift[i] = dr;
    });
    for (std::size_t i = 0; i < n; ++i)
      cloud.position[i] += shift[i];
  }
};

} // namespace mpslab
