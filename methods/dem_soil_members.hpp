// The soil particles as DEM sees them: a compact copy of the cloud's soil members (local index k =
// 0..n-1, in cloud order), each belonging to one rigid body (a free grain is a body of one member).
// Mass m_k = rho_k L_k^D (per unit depth in 2-D; docs/method.md section 1). The angular velocity is
// a scalar about the out-of-plane axis in 2-D, a vector in 3-D (operators/vec.hpp, Angular<D>).
//
// The soil classes are templates on the dimension D in namespace mpslab::dem, instantiated for 2
// and 3 in their .cpp files; the 2-D instances keep their names in namespace mpslab (SoilMembers =
// dem::SoilMembers<2>, and likewise for the rigid bodies, contacts and the integrator).
#pragma once

#include "operators/vec.hpp"

#include <cstddef>
#include <vector>

namespace mpslab {

namespace dem {

// The zero of the angular type: 0 in 2-D, (0, 0, 0) in 3-D.
template <int D>
Angular<D> zero_angular() {
  if constexpr (D == 3)
    return Vec<3>::Zero();
  else
    return 0.0;
}

template <int D>
struct SoilMembers {
  std::vector<Vec<D>> position;
  std::vector<Vec<D>> velocity;
  std::vector<Angular<D>> angular_velocity;
  std::vector<double> diameter;
  std::vector<double> mass;
  std::vector<std::size_t> body; // index of the rigid body the member belongs to

  std::size_t size() const { return position.size(); }
};

} // namespace dem

using SoilMembers = dem::SoilMembers<2>;

} // namespace mpslab
