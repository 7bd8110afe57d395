// Mixed source (Tanaka & Masunaga 2010, JCP 229:4279): divergence-free velocity plus a relaxed
// density term,
//   lap p_i - (alpha rho / dt^2) p_i = (rho / dt) div u*_i - gamma (rho / dt^2) (n_i - n0_i) /
//   n0_i.
// Both n_i and div u*_i are taken at the predicted positions r* (after the explicit step and
// collisions), as PolyMPS does (TinyMPS takes start-of-step positions). Defaults: gamma = 0.01,
// alpha = 0.
#pragma once

#include "operators/policy_parameter.hpp"

#include <string_view>

namespace mpslab {

struct MixedConstraint {
  static constexpr std::string_view name = "mixed";
  static constexpr std::string_view description =
      "(1/dt) div u* - gamma (n* - n0)/(n0 dt^2) (Tanaka & Masunaga 2010)";
  static constexpr bool uses_divergence = true;
  double gamma = 0.01;
  double alpha = 0.0;
  static constexpr auto parameters() {
    return std::array{
        PolicyParameter<MixedConstraint>{"mixed_gamma", &MixedConstraint::gamma, 0.0, 1.0, false,
                                         "weight gamma of the density term of the mixed source"},
        PolicyParameter<MixedConstraint>{"mixed_compressibility", &MixedConstraint::alpha, 0.0,
                                         1e-3, false,
                                         "compressibility alpha in 1/Pa, on the PPE diagonal"}};
  }

  double source(double dt, double n, double n0, double div_u) const {
    return div_u / dt - gamma / (dt * dt) * (n - n0) / n0;
  }
  double diagonal(double dt) const { return alpha / (dt * dt); }
};

} // namespace mpslab
