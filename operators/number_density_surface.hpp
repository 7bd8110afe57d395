// Classic MPS free-surface test (Koshizuka & Oka 1996): particle i is on the free surface when
//   n_i < beta n0_i,   beta = 0.97 (textbook sample code),
// n_i the number density at re_n on the current (predicted) positions, n0_i its reference value.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/policy_parameter.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct NumberDensitySurface {
  static constexpr std::string_view name = "number_density";
  static constexpr std::string_view description =
      "n_i < beta n0_i, beta = 0.97 (Koshizuka & Oka 1996)";
  double beta = 0.97;
  static constexpr auto parameters() {
    return std::array{PolicyParameter<NumberDensitySurface>{
        "beta", &NumberDensitySurface::beta, 0.0, 1.0, true, "surface when n_i < beta n0_i"}};
  }

  template <int D>
  bool at(std::size_t i, NeighbourRange<D> /*pairs*/, const ParticleCloud<D>& /*cloud*/,
          const ReferenceValues& ref, std::span<const double> n) const {
    return n[i] < beta * ref.n0[i];
  }
};

} // namespace mpslab
