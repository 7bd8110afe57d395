// Classic MPS weight: w_ij = w(r_ij, R), no size factor.
#pragma once

#include <string_view>

namespace mpslab {

struct NoWeightScaling {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view description = "w_ij = w(r_ij, R) (classic MPS)";
  // w_ij = w_ji, as a symmetric PPE matrix needs (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = true;
  template <int D>
  static double scale(double /*L_i*/, double /*L_j*/) {
    return 1.0;
  }
};

} // namespace mpslab
