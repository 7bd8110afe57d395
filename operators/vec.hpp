// Small fixed-size vectors for particle positions and velocities, dimension as a template argument.
#pragma once

#include <Eigen/Core>

namespace mpslab {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Angular velocity: a scalar about the out-of-plane axis in 2D, a vector in 3D.
template <int D>
struct AngularTraits;
template <>
struct AngularTraits<2> {
  using type = double;
};
template <>
struct AngularTraits<3> {
  using type = Vec<3>;
};
template <int D>
using Angular = typename AngularTraits<D>::type;

// Out-of-plane cross product in 2D: omega x q = (-omega q_y, omega q_x).
inline Vec<2> cross(double omega, const Vec<2>& q) {
  return Vec<2>(-omega * q.y(), omega * q.x());
}
// z-component of a x b in 2D (torque of a force).
inline double cross(const Vec<2>& a, const Vec<2>& b) {
  return a.x() * b.y() - a.y() * b.x();
}
inline Vec<3> cross(const Vec<3>& omega, const Vec<3>& q) {
  return omega.cross(q);
}

} // namespace mpslab
