// EMPS directional pressure gradient (docs/method.md section 2, a choice: Toyota & Kobayashi's
// directional normalisation of the divergence, Toyota & Kobayashi Table 1, carried over to the
// gradient):
//   d p / d x_k |_i = sum_{j!=i} (p_j - p^_i) r_{k,ij} w_ij / (n_{k,i} r_ij^2),
//   n_{k,i} = sum_j (r_{k,ij}^2 / r_ij^2) w_ij  (instantaneous directional number density),
// p^_i the neighbourhood minimum as in the classic gradient. On a perfect lattice n_{k,i} = n0 / d,
// so it equals the classic gradient there; a direction with n_{k,i} = 0 (no neighbour along k)
// gives 0.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/number_density.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct DirectionalGradient {
  static constexpr std::string_view name = "directional";
  static constexpr std::string_view description =
      "sum (p_j - p^_i) r_k,ij w_ij / (n_k,i r_ij^2), directional normalisation (EMPS)";
  // Linear in p_j - p^_i alone, so that the solid_face soil boundary can mirror one pair term
  // (methods/soil_solid_face.hpp).
  static constexpr bool mirrors_solid_face = true;

  template <int D>
  Vec<D> at(std::size_t i, NeighbourRange<D> pairs, std::span<const double> p,
            std::span<const double> p_hat, const ReferenceValues& /*ref*/) const {
    Vec<D> sum = Vec<D>::Zero(), n_k = Vec<D>::Zero(); // one pass: the sum and n_{k,i} together
    for (const auto& pair : pairs) {
      const double w_over_r2 = pair.w_n / pair.r2;
      sum += ((p[pair.j] - p_hat[i]) * w_over_r2) * pair.r;
      n_k += w_over_r2 * pair.r.cwiseAbs2();
    }
    Vec<D> grad;
    for (int k = 0; k < D; ++k)
      grad[k] = n_k[k] > 0.0 ? sum[k] / n_k[k] : 0.0;
    return grad;
  }
};

} // namespace mpslab
