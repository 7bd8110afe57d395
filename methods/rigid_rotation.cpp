// Rotation of a 3-D rigid body: principal frame, angular velocity, free rotation
// (rigid_rotation.hpp).
#include "methods/rigid_rotation.hpp"

#include "methods/rigid_groups.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace mpslab::dem {

PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  Eigen::Matrix3d axes = solver.eigenvectors(); // columns, eigenvalues ascending
  if (axes.determinant() < 0.0)
    axes.col(2) = -axes.col(2);
  PrincipalFrame frame;
  frame.moments = solver.eigenvalues();
  frame.orientation = Eigen::Quaterniond(axes).normalized();
  return frame;
}

Vec<3> angular_velocity(const Eigen::Quaterniond& orientation, const Vec<3>& moments,
                        const Vec<3>& angular_momentum) {
  const Vec<3> body = orientation.conjugate() * angular_momentum;
  return orientation * Vec<3>(body.cwiseQuotient(moments));
}

namespace {

// The exact flow of l_a^2 / (2 I_a) over time s: R <- R R_a(phi), l <- R_a(-phi) l.
void rotate_about_axis(int a, double s, Eigen::Quaterniond& orientation, Vec<3>& l,
                       const Vec<3>& moments) {
  const double phi = s * l[a] / moments[a];
  const Vec<3> axis = Vec<3>::Unit(a);
  orientation = orientation * Eigen::Quaterniond(Eigen::AngleAxisd(phi, axis));
  l = Eigen::AngleAxisd(-phi, axis) * l;
}

} // namespace

void free_rotation(Eigen::Quaterniond& orientation, const Vec<3>& moments,
                   const Vec<3>& angular_momentum, double t) {
  Vec<3> l = orientation.conjugate() * angular_momentum;
  rotate_about_axis(0, 0.5 * t, orientation, l, moments);
  rotate_about_axis(1, 0.5 * t, orientation, l, moments);
  rotate_about_axis(2, t, orientation, l, moments);
  rotate_about_axis(1, 0.5 * t, orientation, l, moments);
  rotate_about_axis(0, 0.5 * t, orientation, l, moments);
  orientation.normalize();
}

Eigen::Matrix3d RotationState<3>::world_inertia() const {
  const Eigen::Matrix3d R = rotation();
  return R * principal_inertia.asDiagonal() * R.transpose();
}

// The rotational state of a 3-D body: inertia tensor about the centre of mass (member spheres
// included), principal frame, body-frame offsets and angular momentum.
void set_rotation(RigidBody<3>& body, const SoilMembers<3>& soil) {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Vec<3> momentum = Vec<3>::Zero();
  std::vector<Vec<3>> r;
  for (std::size_t m : body.members) {
    const Vec<3> q =
        body.members.size() == 1 ? Vec<3>::Zero() : Vec<3>(soil.position[m] - body.centre);
    const double radius = 0.5 * soil.diameter[m];
    const double sphere = 0.4 * soil.mass[m] * radius * radius;
    inertia += soil.mass[m] * (q.squaredNorm() * Eigen::Matrix3d::Identity() - q * q.transpose());
    inertia.diagonal().array() += sphere;
    momentum += soil.mass[m] * q.cross(soil.velocity[m] - body.velocity) +
                sphere * soil.angular_velocity[m];
    r.push_back(q);
  }
  PrincipalFrame frame;
  if (body.members.size() == 1)
    frame.moments = inertia.diagonal();
  else
    frame = principal_frame(inertia);
  body.principal_inertia = frame.moments;
  body.orientation = frame.orientation;
  const Eigen::Matrix3d R = frame.orientation.toRotationMatrix();
  for (const Vec<3>& q : r)
    body.body_offset.emplace_back(R.transpose() * q);
  body.angular_momentum = momentum;
  body.angular_velocity = angular_velocity(body.orientation, body.principal_inertia, momentum);
}

} // namespace mpslab::dem
