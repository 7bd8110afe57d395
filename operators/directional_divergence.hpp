// EMPS directional divergence (Toyota & Kobayashi, Table 1):
//   div u_i = sum_{j!=i} sum_k u_{k,ij} r_{k,ij} w_ij / (n_{k,i} r_ij^2),
//   n_{k,i} = sum_j (r_{k,ij}^2 / r_ij^2) w_ij  (instantaneous directional number density).
// Each direction is normalised by its own neighbourhood, so u_k = a x_k gives exactly a on any
// neighbourhood (a grain's cut support, a jittered particle); cross terms (u_k varying along x_m, m
// != k) cancel only on symmetric neighbourhoods. On a perfect lattice n_{k,i} = n0 / d and it
// equals the classic divergence. A direction with n_{k,i} = 0 contributes 0.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/number_density.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct DirectionalDivergence {
  static constexpr std::string_view name = "directional";
  static constexpr std::string_view description =
      "sum_j sum_k u_k,ij r_k,ij w_ij / (n_k,i r_ij^2) (EMPS, Toyota & Kobayashi Table 1)";

  template <int D>
  double at(std::size_t i, NeighbourRange<D> pairs, std::span<const Vec<D>> u,
            const ReferenceValues& /*ref*/) const {
    Vec<D> sum = Vec<D>::Zero(), n_k = Vec<D>::Zero(); // one pass: the sum and n_{k,i} together
    for (const auto& pair : pairs) {
      const double w_over_r2 = pair.w_n / pair.r2;
      sum += (w_over_r2 * (u[pair.j] - u[i])).cwiseProduct(pair.r);
      n_k += w_over_r2 * pair.r.cwiseAbs2();
    }
    double div = 0.0;
    for (int k = 0; k < D; ++k)
      if (n_k[k] > 0.0)
        div += sum[k] / n_k[k];
    return div;
  }
};

} // namespace mpslab
