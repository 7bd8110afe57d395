// Research variant of the EMPS size weight (docs/method.md section 2): w_ij = (L_j / L_i)^d w(r_ij,
// R_ij), the ratio of the volumes the two particles stand for.
#pragma once

#include <cmath>
#include <string_view>

namespace mpslab {

struct VolumeRatioWeight {
  static constexpr std::string_view name = "volume_ratio";
  static constexpr std::string_view description =
      "w_ij = (L_j/L_i)^d w(r_ij, R_ij) (research variant)";
  // w_ij = w_ji, as a symmetric PPE matrix needs (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = false;
  template <int D>
  static double scale(double L_i, double L_j) {
    const double ratio = L_j / L_i;
    double s = ratio;
    for (int k = 1; k < D; ++k)
      s *= ratio;
    return s;
  }
};

} // namespace mpslab
