// EMPS radius (Toyota & Kobayashi, Table 1): the pair radius averages the two diameters,
//   R_ij = re / 2 * (L_i + L_j),
// so a large grain reaches as far as its size and R_ij = R_ji.
#pragma once

#include <string_view>

namespace mpslab {

struct AveragedRadius {
  static constexpr std::string_view name = "averaged";
  static constexpr std::string_view description =
      "R_ij = re/2 (L_i + L_j) (EMPS, Toyota & Kobayashi Table 1)";
  // The pair radius alone keeps the PPE matrix symmetric (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = false;
  static double radius(double re, double L_i, double L_j, double /*l0*/) {
    return 0.5 * re * (L_i + L_j);
  }
};

} // namespace mpslab
