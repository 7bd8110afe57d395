// CMPS antisymmetric pressure gradient (Khayyer & Gotoh 2008, Coastal Eng. J. 50:179):
//   grad p_i = (d / n0_i) sum_{j!=i} ((p_i + p_j) - (p^_i + p^_j)) r_ij w_ij / r_ij^2,
// with p^ the neighbourhood minimum of the classic gradient. With w_ij = w_ji and n0_i = n0_j the
// pair terms are antisymmetric, so the pair forces cancel and linear momentum is conserved; with
// size-scaled weights they are not.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct CmpsGradient {
  static constexpr std::string_view name = "cmps";
  static constexpr std::string_view description =
      "(d/n0) sum ((p_i + p_j) - (p^_i + p^_j)) r_ij w_ij / r_ij^2, antisymmetric (Khayyer & Gotoh "
      "2008)";
  // Linear in p_j - p^_i alone, so that the solid_face soil boundary can mirror one pair term
  // (methods/soil_solid_face.hpp).
  static constexpr bool mirrors_solid_face = false; // also reads p^_j

  template <int D>
  Vec<D> at(std::size_t i, NeighbourRange<D> pairs, std::span<const double> p,
            std::span<const double> p_hat, const ReferenceValues& ref) const {
    Vec<D> sum = Vec<D>::Zero();
    for (const auto& pair : pairs) {
      const double difference = (p[i] + p[pair.j]) - (p_hat[i] + p_hat[pair.j]);
      sum += (difference * pair.w_n / pair.r2) * pair.r;
    }
    return ref.n0[i] > 0.0 ? Vec<D>(sum * (D / ref.n0[i])) : Vec<D>::Zero();
  }
};

} // namespace mpslab
