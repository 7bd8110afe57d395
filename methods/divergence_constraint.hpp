// EMPS incompressibility (Toyota & Kobayashi, Table 1): a divergence-free velocity,
//   lap p_i = (rho / dt_MPS) div u*_i,
// so that no reference number density is needed when sizes differ. Drifts in volume (nothing
// restores n0).
#pragma once

#include <string_view>

namespace mpslab {

struct DivergenceConstraint {
  static constexpr std::string_view name = "divergence";
  static constexpr std::string_view description =
      "(1/dt) div u* source (EMPS, Toyota & Kobayashi Table 1)";
  static constexpr bool uses_divergence = true;

  double source(double dt, double /*n*/, double /*n0*/, double div_u) const { return div_u / dt; }
  double diagonal(double /*dt*/) const { return 0.0; }
};

} // namespace mpslab
