// Classic MPS incompressibility (Koshizuka & Oka 1996): keep the particle number density at n0,
//   lap p_i - (alpha rho / dt^2) p_i = -gamma (rho / dt^2) (n*_i - n0_i) / n0_i,
// with relaxation gamma and compressibility alpha (textbook sample code: gamma 0.2, alpha 0.45e-9
// 1/Pa; the defaults are gamma 1, alpha 0.45e-9: without alpha a cluster of unknowns
// weakly tied to the surface makes the matrix nearly singular and a coarse dam break blows up in
// one step). In the variable-density form used by the PPE assembly (rho inside the Laplacian) the
// source is -(gamma / dt^2)(n* - n0)/n0 and the diagonal gains alpha / dt^2.
#pragma once

#include "operators/policy_parameter.hpp"

#include <string_view>

namespace mpslab {

struct DensityConstraint {
  static constexpr std::string_view name = "density";
  static constexpr std::string_view description =
      "(n* - n0)/n0 source (classic MPS, Koshizuka & Oka 1996)";
  static constexpr bool uses_divergence = false;
  double gamma = 1.0;
  double alpha = 0.45e-9; // 1/Pa
  static constexpr auto parameters() {
    return std::array{PolicyParameter<DensityConstraint>{
                          "density_gamma", &DensityConstraint::gamma, 0.0, 1.0, false,
                          "relaxation gamma of the density source (textbook sample code 0.2)"},
                      PolicyParameter<DensityConstraint>{
                          "density_compressibility", &DensityConstraint::alpha, 0.0, 1e-3, false,
                          "compressibility alpha in 1/Pa, on the PPE diagonal"}};
  }

  // Source s_i of lap(p)/rho = s_i, and the diagonal term alpha / dt^2.
  double source(double dt, double n, double n0, double /*div_u*/) const {
    return -gamma / (dt * dt) * (n - n0) / n0;
  }
  double diagonal(double dt) const { return alpha / (dt * dt); }
};

} // namespace mpslab
