// Reference values of the operators (docs/method.md section 2), computed at start, never typed in.
//
// For particle i with diameter L_i, on its reference arrangement A_i (sums over j in A_i):
//   n0_i        = sum s(L_i, L_j) w(r_ij, R_n(i, j))              number density at re_n
//   n0_lap_i    = sum s(L_i, L_j) w(r_ij, R_lap(i, j))            number density at re_lap
//   lambda0_i   = sum r_ij^2 s w(r_ij, R_lap) / n0_lap_i          at re_lap
//   N0_i        = #{ j : r_ij < R_n(i, j) }                       neighbour count at re_n
//   V0_i        = sum V_j w(r_ij, R_n(i, j))                      area test (unscaled weight)
//   V0_scaled_i = sum V_j s(L_i, L_j) w(r_ij, R_n(i, j))          area_scaled test (Toyota &
//   Kobayashi's form)
// with the same radius policy R and weight scaling s as the neighbour list, and V_j = L_j^d.
//
// The reference arrangement: a square (cubic) lattice of spacing l0 (= NeighbourParams::l0), axes
// along x, y(, z), with one lattice point on the (volume-weighted) centroid of the body, and the
// body in place: a particle that is not in a rigid group is the body alone; a soil particle with
// group id g >= 0 brings every member of group g at its current position. Lattice points closer
// than (L_k + l0)/2 to any body particle k are removed (a point at exactly that distance, to 1e-9
// relative, is kept: it touches). So a particle of diameter l0 (fluid, wall, dummy, or soil of
// fluid size) gets the textbook lattice constants (its own lattice point is removed, the others
// kept); a 5x grain sees fluid from 3 l0 on; a hex-packed 19-member group sees its members and the
// fluid outside it. Values depend on the body only, so they are computed once per distinct diameter
// (bodies of one particle) and once per group.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"

#include <cstddef>
#include <vector>

namespace mpslab {

// The reference values of one particle.
struct ReferenceValue {
  double n0 = 0.0;
  double n0_lap = 0.0;
  double lambda0 = 0.0;
  double N0 = 0.0;
  double V0 = 0.0;
  double V0_scaled = 0.0;
};

// Per-particle reference values (structure of arrays), indexed like the cloud.
struct ReferenceValues {
  double l0 = 0.0;              // lattice spacing they were computed on
  double re_n = 0.0;            // and the number-density radius (units of the pair radius policy)
  bool averaged_radius = false; // radius policy: averaged (true) or uniform
  std::vector<double> n0, n0_lap, lambda0, N0, V0, V0_scaled;

  // The radius at which a particle of diameter L sees a lattice point of the reference arrangement.
  double lattice_point_radius(double L) const {
    return averaged_radius ? re_n * 0.5 * (L + l0) : re_n * l0;
  }

  std::size_t size() const { return n0.size(); }
  ReferenceValue at(std::size_t i) const {
    return {n0[i], n0_lap[i], lambda0[i], N0[i], V0[i], V0_scaled[i]};
  }
};

// Values of a particle of diameter L alone in the lattice of spacing params.l0 (the fluid's n0,
// lambda0, ... for L = l0).
template <class R, class S, int D>
ReferenceValue lattice_reference_value(const NeighbourParams& params, double L);

// Values of every particle of the cloud on its own reference arrangement (see above).
template <class R, class S, int D>
ReferenceValues reference_values(const ParticleCloud<D>& cloud, const NeighbourParams& params);

} // namespace mpslab
