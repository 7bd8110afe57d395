// EMPS size-weighted kernel (Toyota & Kobayashi, Table 1): w_ij = (L_j / L_i) w(r_ij, R_ij).
// A large neighbour counts more; note w_ij != w_ji once sizes differ.
#pragma once

#include <string_view>

namespace mpslab {

struct LengthRatioWeight {
  static constexpr std::string_view name = "length_ratio";
  static constexpr std::string_view description =
      "w_ij = (L_j/L_i) w(r_ij, R_ij) (EMPS, Toyota & Kobayashi Table 1)";
  // w_ij = w_ji, as a symmetric PPE matrix needs (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = false;
  template <int D>
  static double scale(double L_i, double L_j) {
    return L_j / L_i;
  }
};

} // namespace mpslab
