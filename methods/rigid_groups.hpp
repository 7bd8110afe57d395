// Rigid bodies of soil members (docs/method.md section 5; Koshizuka's passively moving solid
// written as forces), in 2-D and 3-D.
//
// A body has its centre of mass X = sum m_k x_k / M and fixed body-frame offsets q_k. Members are
// placed at x_k = X + R q_k with velocity v_k = V + omega x R q_k, so their spacing is exact to
// round-off for the whole run. The load from member accelerations a_k (hydrodynamic, including
// gravity) is F = sum m_k a_k, T = sum R q_k x m_k a_k; contact forces add (R q_k + (L_k/2) n) x
// F_c (dem_contacts.hpp). Contacts between members of one body are internal and never made. The
// members' hydrodynamic accelerations keep their gradient pairs with each other: sum_k V_k grad p_k
// is the volume integral of grad p over the body (its buoyancy and drag), and the member-member
// pairs are most of it (docs/method.md section 5).
//
// 2-D: angle theta, R = R(theta), q_k the world offsets at theta = 0 (the initial orientation),
// I = sum m_k |q_k|^2 + sum m_k L_k^2 / 8 (member discs); a free grain has q = 0, I = m L^2 / 8.
// Velocity Verlet: kick omega += (T / I) dt, drift theta += omega dt.
//
// 3-D: the inertia tensor about the centre of mass, I = sum m_k (|r_k|^2 1 - r_k r_k^T) + sum
// (2/5) m_k (L_k/2)^2 1 (member spheres), r_k = x_k - X at the start; the body frame is its
// principal frame, I = R diag(I_1, I_2, I_3) R^T, q_k = R_0^T r_k. R is kept as a unit
// quaternion. The angular state is the world angular momentum L, omega = R diag(1/I_a) R^T L. A
// free grain: q = 0, I_a = (2/5) m (L/2)^2. Velocity Verlet with the same kick-drift-kick
// structure:
//   kick:  L += T dt;
//   drift: X += V dt, and the free rotation over dt by the symmetric splitting of the rigid-body
//          kinetic energy into its three principal terms L_a^2 / (2 I_a), each flowed exactly
//          (a rotation about body axis a by phi_a = t L_a / I_a, with the body-frame momentum
//          rotated by -phi_a), in the order 1 (dt/2), 2 (dt/2), 3 (dt), 2 (dt/2), 1 (dt/2):
//          Dullweber, Leimkuhler & McLachlan (1997), J. Chem. Phys. 107:5840, the splitting that
//          NO_SQUISH (Miller, Eleftheriou, Pattnaik, Ndirango, Newns & Martyna 2002, J. Chem. Phys.
//          116:8649) writes on quaternion momenta. Symplectic and time-reversible: a free body
//          keeps its world L exactly (the drift does not touch it) and its energy to O(dt^2)
//          without drift. The quaternion is renormalised after every drift, so R stays orthonormal.
#pragma once

#include "methods/dem_soil_members.hpp"
#include "operators/vec.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

namespace mpslab {

namespace dem {

// Force and torque (about the body's centre of mass); per unit depth in 2-D.
template <int D>
struct BodyLoad {
  Vec<D> force = Vec<D>::Zero();
  Angular<D> torque = zero_angular<D>();

  BodyLoad& operator+=(const BodyLoad& other) {
    force += other.force;
    torque += other.torque;
    return *this;
  }
};

// The rotational state: angle and scalar inertia in 2-D, quaternion, principal moments and
// angular momentum in 3-D.
template <int D>
struct RotationState;

template <>
struct RotationState<2> {
  double inertia = 0.0;
  double angle = 0.0;
  double angular_velocity = 0.0;
};

template <>
struct RotationState<3> {
  Vec<3> principal_inertia = Vec<3>::Zero();                       // I_1, I_2, I_3 (body frame)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); // body frame -> world
  Vec<3> angular_momentum = Vec<3>::Zero(); // L about the centre of mass, world frame
  Vec<3> angular_velocity = Vec<3>::Zero(); // omega = I_world^-1 L, world frame

  Eigen::Matrix3d rotation() const { return orientation.toRotationMatrix(); }
  // I_world = R diag(I_a) R^T.
  Eigen::Matrix3d world_inertia() const;
};

template <int D>
struct RigidBody : RotationState<D> {
  int group = -1;                   // rigid-group id of the cloud, -1 for a free grain
  std::vector<std::size_t> members; // local soil indices (SoilMembers)
  std::vector<Vec<D>> body_offset;  // q_k in the body frame
  double mass = 0.0;
  Vec<D> centre = Vec<D>::Zero();
  Vec<D> velocity = Vec<D>::Zero();

  // R q_k: the member's current offset from the centre of mass.
  Vec<D> offset(std::size_t k) const;
  // Largest distance of a member's surface from the centre of mass.
  double radius(const SoilMembers<D>& soil) const;
};

// The body made of the given members in their current state: mass, centre, inertia, offsets, and
// the rigid motion with the members' linear and angular momentum (V = sum m v / M, omega = I^-1 L).
template <int D>
RigidBody<D> make_rigid_body(int group, std::vector<std::size_t> members,
                             const SoilMembers<D>& soil);

// Writes the members' positions, velocities and angular velocities from the body's state.
template <int D>
void place_members(const RigidBody<D>& body, SoilMembers<D>& soil);
// Writes only the members' velocities and angular velocities (positions unchanged).
template <int D>
void set_member_velocities(const RigidBody<D>& body, SoilMembers<D>& soil);

// F = sum m_k a_k and T = sum R q_k x m_k a_k over the members, a indexed by local soil index.
template <int D>
BodyLoad<D> member_acceleration_load(const RigidBody<D>& body, const SoilMembers<D>& soil,
                                     std::type_identity_t<std::span<const Vec<D>>> acceleration);

// Half of a velocity-Verlet step: V += (F / M) dt, and omega += (T / I) dt (2-D) or L += T dt
// (3-D).
template <int D>
void kick(RigidBody<D>& body, const BodyLoad<D>& load, double dt);
// X += V dt, and theta += omega dt (2-D) or the free rotation over dt (3-D, the splitting above).
template <int D>
void drift(RigidBody<D>& body, double dt);
// Sets the body at rest: V = 0, omega = 0 (and L = 0 in 3-D).
template <int D>
void stop(RigidBody<D>& body);

// The smallest mass a contact on one of the body's members can feel (the body's apparent mass at
// the contact point): a force f along a unit direction t at lever arm rho from the centre of mass
// accelerates that point along t by f (1/M + (rho x t) . I^-1 (rho x t)). In 2-D that is
// (rho x t)^2 / I; in 3-D it is at most |rho x t|^2 / I_min, I_min the smallest principal moment.
// A normal force acts through the member's centre, |rho x n| <= |q_k|; a tangential force acts at
// the member's surface, |rho x t| <= |q_k| + L_k/2. So, with I_min = I in 2-D,
//   m_n = 1 / (1/M + max_k |q_k|^2 / I_min),   m_t = 1 / (1/M + max_k (|q_k| + L_k/2)^2 / I_min).
// A free grain (q = 0): m_n = m, and m_t = m/3 for a disc (I = m L^2/8), 2 m/7 for a sphere
// (I = m L^2/10). A 19-member hexagonal group of members m: M = 19 m, m_n = 7.6 m, m_t = 5.7 m: a
// contact on its rim moves the rim 2.5-3.3 times as easily as the group's mass alone says.
struct ContactMasses {
  double normal = 0.0;
  double tangential = 0.0;
};
template <int D>
ContactMasses contact_masses(const RigidBody<D>& body, const SoilMembers<D>& soil);

// Kinetic energy (per unit depth in 2-D): (M |V|^2 + I omega^2) / 2, in 3-D (M |V|^2 + L.omega)/2.
template <int D>
double kinetic_energy(const RigidBody<D>& body);

} // namespace dem

using BodyLoad = dem::BodyLoad<2>;
using RigidBody = dem::RigidBody<2>;
using ContactMasses = dem::ContactMasses;

} // namespace mpslab
