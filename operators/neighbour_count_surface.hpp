// Neighbour-count free-surface test (Tanaka & Masunaga 2010, JCP 229:4279): particle i is on the
// surface when
//   N_i < ratio N0_i,   ratio = 0.85,
// N_i the number of neighbours within re_n on the current positions, N0_i its reference value.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/number_density.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/policy_parameter.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct NeighbourCountSurface {
  static constexpr std::string_view name = "neighbour_count";
  static constexpr std::string_view description = "N_i < 0.85 N0_i (Tanaka & Masunaga 2010)";
  double ratio = 0.85;
  static constexpr auto parameters() {
    return std::array{PolicyParameter<NeighbourCountSurface>{
        "count_ratio", &NeighbourCountSurface::ratio, 0.0, 1.0, true,
        "surface when the neighbour count < ratio x that of the full lattice"}};
  }

  template <int D>
  bool at(std::size_t i, NeighbourRange<D> pairs, const ParticleCloud<D>& /*cloud*/,
          const ReferenceValues& ref, std::span<const double> /*n*/) const {
    return neighbour_count_of<D>(pairs) < ratio * ref.N0[i];
  }
};

} // namespace mpslab
