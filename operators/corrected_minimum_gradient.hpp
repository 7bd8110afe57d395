// The classic MPS gradient with the corrective matrix, the "gradient correction" of Khayyer & Gotoh
// (2011), Appl. Ocean Res. 33:285 (their GC applied to the p^ form of Koshizuka et al. 1998):
//   grad p_i = C_i^{-1} sum_{j!=i} (p_j - p^_i) r_ij w_ij / r_ij^2,
//   C_i      = sum_{j!=i} w_ij r_ij (x) r_ij / r_ij^2,   p^_i as in classic_gradient.hpp
// (the classic d / n0_i where C_i is near singular, corrected_gradient.hpp). It keeps p^, so every
// pair term stays repulsive, and C_i removes the first-order error of a non-isotropic neighbourhood
// from the p_j - p_i part; the p_i - p^_i part is the classic repulsion turned by C_i^{-1}. On a
// full lattice C_i = (n0_i / d) I and it is the classic gradient (a candidate against the
// pressure noise of disordered still water). Dummy particles carry no pressure: as for the
// corrected gradient, they must lie beyond re_n of the particles that use it.
#pragma once

#include "operators/corrected_gradient.hpp"

#include <span>
#include <string_view>

namespace mpslab {

struct CorrectedMinimumGradient {
  static constexpr std::string_view name = "corrected_minimum";
  static constexpr std::string_view description =
      "C_i^-1 sum (p_j - p^_i) r_ij w_ij / r_ij^2, corrective matrix on the classic p^ form "
      "(Khayyer & Gotoh 2011)";
  // Linear in p_j - p^_i alone, so that the solid_face soil boundary can mirror one pair term
  // (methods/soil_solid_face.hpp).
  static constexpr bool mirrors_solid_face = false; // C_i over every pair

  template <int D>
  Vec<D> at(std::size_t i, NeighbourRange<D> pairs, std::span<const double> p,
            std::span<const double> p_hat, const ReferenceValues& ref) const {
    return corrected_pressure_sum<D>(i, pairs, p, p_hat[i], ref);
  }
};

} // namespace mpslab
