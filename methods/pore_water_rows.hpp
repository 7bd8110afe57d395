// The rows of the pressure Poisson equation that stand for pore water under the pore_head soil
// pressure (soil_pressure.hpp; docs/method.md section 3.5): which rows touch soil, and the
// piezometric-head form of a row.
//
// Head form of row i (Darcy's law in a still bed, e.g. Bear 1972, Dynamics of Fluids in Porous
// Media, ch. 5): with h = p + rho_w g y the row
//   sum_j a_ij (h_i - h_j) + d_i p_i = b_i
// becomes, in the pressure unknowns,
//   sum_j a_ij (p_i - p_j) + d_i p_i = b_i + rho_w g sum_j a_ij (y_j - y_i),
// so the hydrostatic pressure solves a still row exactly whatever its stencil; a_ij are the pair
// coefficients of the assembled row (weight times density factor), over the pairs the row counts,
// neighbours on the free surface (p_j = 0) included.
#pragma once

#include "methods/ppe_system.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"

#include <span>
#include <vector>

namespace mpslab {

// Whether particle i has a soil particle within its number-density radius.
template <int D>
bool soil_in_range(const ParticleCloud<D>& cloud, const NeighbourRange<D>& pairs) {
  for (const auto& pair : pairs)
    if (pair.w_n > 0.0 && cloud.kind[pair.j] == ParticleKind::soil)
      return true;
  return false;
}

// Whether particle i has a neighbour j within its Laplacian radius for which chosen(j) holds.
template <int D, class Chosen>
bool laplacian_neighbour(const NeighbourRange<D>& pairs, const Chosen& chosen) {
  for (const auto& pair : pairs)
    if (pair.w_lap > 0.0 && chosen(static_cast<std::size_t>(pair.j)))
      return true;
  return false;
}

// The wet rows among soil particles and walls with soil in range: those under water. A row is
// wet when a fluid particle within its Laplacian radius is interior water (not free surface in
// the ordinary test), or, by a flood fill, when a wet row within that radius sits no lower than
// it less half its own diameter: the fill runs sideways and down, never up, so the whole of a
// submerged pile is wet (its members far from any pore water included), a pile standing out of
// the water is wet only below the water's contact, and spray (which is free surface) wets
// nothing. A dry row keeps the ordinary surface test and p = 0.
template <int D>
void mark_wet_soil(const ParticleCloud<D>& cloud, const NeighbourList<D>& list,
                   std::span<const char> surface, std::vector<char>& wet) {
  const std::size_t n = cloud.size();
  wet.assign(n, 0);
  std::vector<char> candidate(n, 0);
  std::vector<std::size_t> front;
  auto interior_water = [&](std::size_t j) {
    return cloud.kind[j] == ParticleKind::fluid && !surface[j];
  };
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleKind kind = cloud.kind[i];
    candidate[i] = kind == ParticleKind::soil ||
                   (kind == ParticleKind::wall && soil_in_range(cloud, list.of(i)));
    if (candidate[i] && laplacian_neighbour(list.of(i), interior_water)) {
      wet[i] = 1;
      front.push_back(i);
    }
  }
  while (!front.empty()) {
    const std::size_t i = front.back();
    front.pop_back();
    for (const auto& pair : list.of(i)) {
      const auto j = static_cast<std::size_t>(pair.j);
      if (pair.w_lap > 0.0 && candidate[j] && !wet[j] &&
          cloud.position[j].y() <= cloud.position[i].y() + 0.5 * cloud.diameter[j]) {
        wet[j] = 1;
        front.push_back(j);
      }
    }
  }
}

// Gives cleared rows their surface flag back where clearing them left a set of unknowns with no
// free-surface row in reach: a connected set of non-surface particles (linked by Laplacian pairs)
// none of which has a surface neighbour fixes its pressure only up to a constant, a pure Neumann
// problem with no solution for a general source (a droplet of spray on a dry pile, say). Such a
// set that holds a row of `cleared` gets the flags of its cleared rows back; a set the ordinary
// surface test already left unanchored is not this rule's business.
template <int D>
void restore_unanchored_surface(const ParticleCloud<D>& cloud, const NeighbourList<D>& list,
                                std::span<const char> cleared, std::vector<char>& surface) {
  const std::size_t n = cloud.size();
  std::vector<char> seen(n, 0);
  std::vector<std::size_t> members, front;
  auto unknown = [&](std::size_t j) { return !surface[j] && cloud.kind[j] != ParticleKind::dummy; };
  for (std::size_t start = 0; start < n; ++start) {
    if (!cleared[start] || seen[start])
      continue;
    members.clear();
    front.assign(1, start);
    seen[start] = 1;
    bool anchored = false;
    while (!front.empty()) {
      const std::size_t i = front.back();
      front.pop_back();
      members.push_back(i);
      for (const auto& pair : list.of(i)) {
        if (!(pair.w_lap > 0.0))
          continue;
        const auto j = static_cast<std::size_t>(pair.j);
        if (surface[j] && cloud.kind[j] != ParticleKind::dummy)
          anchored = true;
        else if (unknown(j) && !seen[j]) {
          seen[j] = 1;
          front.push_back(j);
        }
      }
    }
    if (!anchored)
      for (const std::size_t i : members)
        if (cleared[i])
          surface[i] = 1;
  }
}

// The pore_head surface rule: marks the wet rows (mark_wet_soil), clears the surface flag of every
// pore-water row (a wet row, or a fluid particle with soil in range and a wet row within its
// Laplacian radius), and gives back the flags of a cleared set that no free-surface row anchors
// (restore_unanchored_surface).
template <int D>
void clear_pore_water_surface(const ParticleCloud<D>& cloud, const NeighbourList<D>& list,
                              std::vector<char>& surface, std::vector<char>& wet) {
  mark_wet_soil(cloud, list, surface, wet);
  std::vector<char> cleared(cloud.size(), 0);
  for_each_particle(cloud.size(), [&](std::size_t i) {
    if (!surface[i])
      return;
    const bool pore_water = cloud.kind[i] == ParticleKind::fluid &&
                            soil_in_range(cloud, list.of(i)) &&
                            laplacian_neighbour(list.of(i), [&](std::size_t j) { return wet[j]; });
    if (wet[i] || pore_water) {
      surface[i] = 0;
      cleared[i] = 1;
    }
  });
  restore_unanchored_surface(cloud, list, cleared, surface);
}

// Adds rho_w g sum_j a_ij (y_j - y_i) to the right-hand side of every row whose particle is marked
// by `in_head_form`; `weight` and `factor` are those the row was assembled with.
template <int D, class Rows, class Weight, class Factor>
void add_piezometric_head(const ParticleCloud<D>& cloud, const NeighbourList<D>& list,
                          std::span<const char> face, const Rows& in_head_form, double rho_w_g,
                          const Weight& weight, const Factor& factor, PpeSystem& system) {
  for_each_particle(system.particle_of.size(), [&](std::size_t row) {
    const std::size_t i = system.particle_of[row];
    if (!in_head_form(i))
      return;
    double sum = 0.0;
    for (const auto& pair : list.of(i))
      if (ppe_pair_counted(cloud, face, i, pair))
        sum += weight(pair) * factor(i, static_cast<std::size_t>(pair.j)) * pair.r.y();
    system.b[static_cast<Eigen::Index>(row)] += rho_w_g * sum;
  });
}

} // namespace mpslab
