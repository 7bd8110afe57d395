// Inverse-square Laplacian (a choice for particles of different sizes): the
// pair weights w_ij / r_ij^2 of the gradient and divergence, normalised by the instantaneous
// number density at the Laplacian radius re_lap:
//   lap phi_i = (2d / n_i) sum_{j!=i} (phi_j - phi_i) w_ij / r_ij^2,   n_i = sum_{j!=i} w_ij.
// Taylor: sum (phi_j - phi_i) w / r^2 = (1/2) sum_k H_kk n_k,i (+ odd terms that cancel on a
// symmetric neighbourhood), n_k,i = sum (r_k^2 / r^2) w, so it is exact for any quadratic field on
// an isotropic neighbourhood and equals the classic Laplacian there to O(h^2).
// Why: the instantaneous Laplacian's normaliser sum r^2 w is dominated by a large grain (a 5 l0
// grain at 3 l0 contributes 5 x 2.1 x 9 l0^2 = 95 l0^2, the fluid around ~20 l0^2), so at a fluid
// particle beside a grain its fluid couplings are 4-5 times too weak against what the gradient and
// the divergence (weights w / r^2, where the grain counts about as much as one fluid neighbour)
// deliver. The projection then overshoots there: the divergence after the correction changes
// sign and grows 3-9 times per step (measured in the seed case), and the run blows up at the
// front's impact on the pile. With w / r^2 the grain no longer dominates the row.
// Row coefficient c_i = 2d / n_i, pair weight w_lap_ij / r_ij^2; the matrix is non-symmetric
// (per-row normalisation) and row-scaled symmetric like the instantaneous one.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/reference_values.hpp"

#include <string_view>

namespace mpslab {

struct InverseSquareLaplacian {
  static constexpr std::string_view name = "inverse_square";
  static constexpr std::string_view description =
      "(2d/n_i) sum (phi_j - phi_i) w_ij / r_ij^2, instantaneous n_i (gradient-like pair weights)";
  // Pair coefficients with one normalisation for every row, as a symmetric PPE matrix needs
  // (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = false;

  template <int D>
  double coefficient(std::size_t /*i*/, NeighbourRange<D> pairs,
                     const ReferenceValues& /*ref*/) const {
    double n = 0.0;
    for (const auto& pair : pairs)
      n += pair.w_lap;
    return n > 0.0 ? 2.0 * D / n : 0.0;
  }

  template <int D>
  double pair_weight(const NeighbourPair<D>& pair) const {
    return pair.r2 > 0.0 ? pair.w_lap / pair.r2 : 0.0;
  }
};

} // namespace mpslab
