// Classic MPS pressure gradient with the minimum pressure (Koshizuka, Nobe & Oka 1998, IJNMF
// 26:751):
//   grad p_i = (d / n0_i) sum_{j!=i} (p_j - p^_i) r_ij w_ij / r_ij^2,
//   p^_i = min(p_i, min_j p_j) over neighbours j within re_n that are not dummy particles.
// Subtracting p^_i keeps every pair term repulsive (stabilising), at the price of exactness on a
// linear field and of antisymmetry (pair forces do not cancel).
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct ClassicGradient {
  static constexpr std::string_view name = "classic";
  static constexpr std::string_view description = "(d/n0) sum (p_j - p^_i) r_ij w_ij / r_ij^2, p^ "
                                                  "= neighbourhood minimum (Koshizuka et al. 1998)";
  // Linear in p_j - p^_i alone, so that the solid_face soil boundary can mirror one pair term
  // (methods/soil_solid_face.hpp).
  static constexpr bool mirrors_solid_face = true;

  template <int D>
  Vec<D> at(std::size_t i, NeighbourRange<D> pairs, std::span<const double> p,
            std::span<const double> p_hat, const ReferenceValues& ref) const {
    Vec<D> sum = Vec<D>::Zero();
    for (const auto& pair : pairs)
      sum += ((p[pair.j] - p_hat[i]) * pair.w_n / pair.r2) * pair.r;
    return ref.n0[i] > 0.0 ? Vec<D>(sum * (D / ref.n0[i])) : Vec<D>::Zero();
  }
};

} // namespace mpslab
