// EMPS Laplacian (docs/method.md section 2, a choice): the classic normalisation lambda0 n0
// replaced by its instantaneous value lambda_i n_i = sum_j r_ij^2 w_ij, at the Laplacian radius
// re_lap:
//   lap phi_i = 2d sum_{j!=i} (phi_j - phi_i) w_ij / sum_{j!=i} r_ij^2 w_ij.
// Row coefficient c_i = 2d / sum_j r_ij^2 w_lap_ij. It equals the classic Laplacian on the
// reference lattice, is exact for phi = |x|^2 on any neighbourhood, and makes the pressure matrix
// non-symmetric (per-row normalisation).
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct InstantaneousLaplacian {
  static constexpr std::string_view name = "instantaneous";
  static constexpr std::string_view description =
      "2d sum (phi_j - phi_i) w_ij / sum r_ij^2 w_ij, instantaneous lambda n (EMPS)";
  // Pair coefficients with one normalisation for every row, as a symmetric PPE matrix needs
  // (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = false;

  template <int D>
  double coefficient(std::size_t /*i*/, NeighbourRange<D> pairs,
                     const ReferenceValues& /*ref*/) const {
    double denominator = 0.0;
    for (const auto& pair : pairs)
      denominator += pair.r2 * pair.w_lap;
    return denominator > 0.0 ? 2.0 * D / denominator : 0.0;
  }

  template <int D>
  double pair_weight(const NeighbourPair<D>& pair) const {
    return pair.w_lap;
  }
};

} // namespace mpslab
