// Classic MPS radius (Koshizuka & Oka 1996): one interaction radius for every pair, R = re * l0.
#pragma once

#include <string_view>

namespace mpslab {

struct UniformRadius {
  static constexpr std::string_view name = "uniform";
  static constexpr std::string_view description = "R = re * l0 for every pair (classic MPS)";
  // The pair radius alone keeps the PPE matrix symmetric (docs/method.md section 2).
  static constexpr bool keeps_ppe_symmetric = true;
  static double radius(double re, double /*L_i*/, double /*L_j*/, double l0) { return re * l0; }
};

} // namespace mpslab
