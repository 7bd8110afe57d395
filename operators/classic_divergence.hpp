// Classic MPS divergence (Koshizuka & Oka 1996; Toyota & Kobayashi Table 1, "classic MPS" column):
//   div u_i = (d / n0_i) sum_{j!=i} (u_ij . r_ij) w_ij / r_ij^2,
//   u_ij = u_j - u_i,  r_ij = r_j - r_i.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct ClassicDivergence {
  static constexpr std::string_view name = "classic";
  static constexpr std::string_view description =
      "(d/n0) sum (u_ij . r_ij) w_ij / r_ij^2 (Koshizuka & Oka 1996)";

  template <int D>
  double at(std::size_t i, NeighbourRange<D> pairs, std::span<const Vec<D>> u,
            const ReferenceValues& ref) const {
    double sum = 0.0;
    for (const auto& pair : pairs)
      sum += (u[pair.j] - u[i]).dot(pair.r) * pair.w_n / pair.r2;
    return ref.n0[i] > 0.0 ? sum * D / ref.n0[i] : 0.0;
  }
};

} // namespace mpslab
