// EMPS free-surface test (Toyota & Kobayashi, Table 1; docs/method.md section 2, default
// form):
//   sum_{j!=i} V_j w(r_ij, R_ij) < c' V0_i,   c' = 0.97 (a choice; Toyota & Kobayashi give none),
// V_j = L_j^d the particle volume (area in 2D), w the unscaled weight at re_n, V0_i the same sum on
// the reference arrangement. The weight is unscaled because V_j already carries the size: with the
// L_j/L_i factor as well, one grain outweighs a whole fluid neighbourhood (area_scaled_surface.hpp
// is that variant).
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/policy_parameter.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

template <int D>
double particle_volume(double L) {
  double V = L;
  for (int k = 1; k < D; ++k)
    V *= L;
  return V;
}

struct AreaSurface {
  static constexpr std::string_view name = "area";
  static constexpr std::string_view description =
      "sum V_j w(r_ij, R_ij) < c' V0_i, unscaled weight, c' = 0.97 (EMPS)";
  double c = 0.97;
  static constexpr auto parameters() {
    return std::array{PolicyParameter<AreaSurface>{
        "area_c", &AreaSurface::c, 0.0, 1.0, true,
        "surface when the neighbours cover less than c' of the full area"}};
  }

  template <int D>
  bool at(std::size_t i, NeighbourRange<D> pairs, const ParticleCloud<D>& cloud,
          const ReferenceValues& ref, std::span<const double> /*n*/) const {
    double area = 0.0;
    for (const auto& pair : pairs)
      area += particle_volume<D>(cloud.diameter[pair.j]) * pair.w_n_raw;
    return area < c * ref.V0[i];
  }
};

} // namespace mpslab
