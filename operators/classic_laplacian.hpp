// Classic MPS Laplacian (Koshizuka & Oka 1996, Nucl. Sci. Eng. 123:421), at the Laplacian radius
// re_lap:
//   lap phi_i = (2d / (lambda0_i n0_i)) sum_{j!=i} (phi_j - phi_i) w_ij,
//   lambda0 = sum r^2 w / sum w and n0 on the reference arrangement (reference_values.hpp), both at
//   re_lap.
// Row coefficient c_i = 2d / (lambda0_i n0_lap_i): lap phi_i = c_i sum_j w_lap_ij (phi_j - phi_i).
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct ClassicLaplacian {
  static constexpr std::string_view name = "classic";
  static constexpr std::string_view description =
      "(2d/(lambda0 n0)) sum (phi_j - phi_i) w_ij, reference lambda0, n0 (Koshizuka & Oka 1996)";
  // Pair coefficients with one normalisation for every row, as a symmetric PPE matrix needs
  // (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = true;

  template <int D>
  double coefficient(std::size_t i, NeighbourRange<D> /*pairs*/, const ReferenceValues& ref) const {
    const double denominator = ref.lambda0[i] * ref.n0_lap[i];
    return denominator > 0.0 ? 2.0 * D / denominator : 0.0;
  }

  template <int D>
  double pair_weight(const NeighbourPair<D>& pair) const {
    return pair.w_lap;
  }
};

} // namespace mpslab
