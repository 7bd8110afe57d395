// First-order consistent pressure gradient with the corrective matrix (Randles & Libersky 1996,
// CMAME 139:375; in MPS: Khayyer & Gotoh 2011, Appl. Ocean Res. 33:285; the first-order
// LSMPS of Tamai & Koshizuka 2014 is the same at this order):
//   grad p_i = C_i^{-1} sum_{j!=i} (p_j - p_i) r_ij w_ij / r_ij^2,
//   C_i      = sum_{j!=i} w_ij r_ij (x) r_ij / r_ij^2
// (the d / n0 of the classic form cancels). Exact for any linear field on any arrangement, so a
// particle moved in a hydrostatic field feels the same rho g: no negative stiffness. The classic
// gradient's p^ (every pair repulsive) is gone; with it the pair repulsion under a pressure
// gradient, which on a square lattice makes rows slide against each other
// (experiments/hydrostatic/README.md). Where C_i is near singular (det C_i <= 1e-6 (tr C_i / d)^d:
// neighbours on a line) the classic normalisation d / n0_i is used instead. Dummy particles carry
// no pressure and must lie beyond re_n of every particle that uses this gradient (two wall layers:
// 3 l0 from the first fluid row).
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/reference_values.hpp"

#include <Eigen/LU>

#include <span>
#include <string_view>

namespace mpslab {

// C_i^{-1} sum_j (p_j - base) r_ij w_ij / r_ij^2 with C_i as above (the classic d / n0_i where
// C_i is near singular); base = p_i here, p^_i in corrected_minimum_gradient.hpp.
template <int D>
Vec<D> corrected_pressure_sum(std::size_t i, NeighbourRange<D> pairs, std::span<const double> p,
                              double base, const ReferenceValues& ref) {
  Vec<D> sum = Vec<D>::Zero();
  Eigen::Matrix<double, D, D> C = Eigen::Matrix<double, D, D>::Zero();
  for (const auto& pair : pairs) {
    const double w_over_r2 = pair.w_n / pair.r2;
    sum += ((p[pair.j] - base) * w_over_r2) * pair.r;
    C += w_over_r2 * pair.r * pair.r.transpose();
  }
  const double scale = C.trace() / D;
  double threshold = 1e-6;
  for (int k = 0; k < D; ++k)
    threshold *= scale;
  if (scale > 0.0 && C.determinant() > threshold)
    return C.inverse() * sum;
  return ref.n0[i] > 0.0 ? Vec<D>(sum * (D / ref.n0[i])) : Vec<D>::Zero();
}

struct CorrectedGradient {
  static constexpr std::string_view name = "corrected";
  static constexpr std::string_view description =
      "C_i^-1 sum (p_j - p_i) r_ij w_ij / r_ij^2, corrective matrix (Randles & Libersky 1996)";
  // Linear in p_j - p^_i alone, so that the solid_face soil boundary can mirror one pair term
  // (methods/soil_solid_face.hpp).
  static constexpr bool mirrors_solid_face = false; // C_i over every pair

  template <int D>
  Vec<D> at(std::size_t i, NeighbourRange<D> pairs, std::span<const double> p,
            std::span<const double> /*p_hat*/, const ReferenceValues& ref) const {
    return corrected_pressure_sum<D>(i, pairs, p, p[i], ref);
  }
};

} // namespace mpslab
