// Toyota & Kobayashi's literal EMPS free-surface test (Toyota & Kobayashi, Table 1), with the
// size-scaled weight:
//   sum_{j!=i} V_j w_ij < c' V0_i,   w_ij = s(L_i, L_j) w(r_ij, R_ij),   c' = 0.97,
// V0_i the same sum on the reference arrangement. Kept as a variant to report against the default
// `area` test: next to a grain the scaled sum is dominated by the grain, so fluid touching a grain
// is hardly ever surface.
#pragma once

#include "operators/area_surface.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/policy_parameter.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct AreaScaledSurface {
  static constexpr std::string_view name = "area_scaled";
  static constexpr std::string_view description =
      "sum V_j w_ij < c' V0_i with the size-scaled weight (Toyota & Kobayashi's literal form), c' "
      "= 0.97";
  double c = 0.97;
  static constexpr auto parameters() {
    return std::array{PolicyParameter<AreaScaledSurface>{
        "area_c", &AreaScaledSurface::c, 0.0, 1.0, true,
        "surface when the neighbours cover less than c' of the full area"}};
  }

  template <int D>
  bool at(std::size_t i, NeighbourRange<D> pairs, const ParticleCloud<D>& cloud,
          const ReferenceValues& ref, std::span<const double> /*n*/) const {
    double area = 0.0;
    for (const auto& pair : pairs)
      area += particle_volume<D>(cloud.diameter[pair.j]) * pair.w_n;
    return area < c * ref.V0_scaled[i];
  }
};

} // namespace mpslab
