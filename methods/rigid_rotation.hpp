// Rotation of a 3-D rigid body (rigid_groups.hpp): its principal frame, its angular velocity, and
// its free rotation over one drift.
//
// Principal frame: the symmetric inertia tensor I = E diag(I_1, I_2, I_3) E^T, E orthonormal with
// det E = +1 (columns the principal axes, I_1 <= I_2 <= I_3); the orientation R_0 = E.
// Angular velocity from the world angular momentum L: omega = R diag(1/I_a) R^T L.
// Free rotation over t (Dullweber, Leimkuhler & McLachlan 1997, J. Chem. Phys. 107:5840; the
// same splitting as NO_SQUISH, Miller et al. 2002, J. Chem. Phys. 116:8649): with the body-frame
// momentum l = R^T L, the kinetic energy sum_a l_a^2 / (2 I_a) is split into its three
// terms, each flowed exactly: term a rotates the body about its axis a by phi = s l_a / I_a,
//   R <- R R_a(phi),   l <- R_a(-phi) l   (so R l, the world L, is unchanged),
// in the symmetric sequence 1 (t/2), 2 (t/2), 3 (t), 2 (t/2), 1 (t/2), second order and
// time-reversible. The quaternion is renormalised at the end.
#pragma once

#include "methods/dem_soil_members.hpp"
#include "operators/vec.hpp"

#include <Eigen/Geometry>

namespace mpslab::dem {

template <int D>
struct RigidBody;

struct PrincipalFrame {
  Vec<3> moments = Vec<3>::Zero();                                 // I_1 <= I_2 <= I_3
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); // body frame -> world
};

PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia);

// omega = R diag(1/I_a) R^T L.
Vec<3> angular_velocity(const Eigen::Quaterniond& orientation, const Vec<3>& moments,
                        const Vec<3>& angular_momentum);

// Rotates the orientation by the free motion of a body of the given principal moments and world
// angular momentum over time t (the splitting above); L is unchanged.
void free_rotation(Eigen::Quaterniond& orientation, const Vec<3>& moments,
                   const Vec<3>& angular_momentum, double t);

// The rotational state of a body of 3-D members with its mass, centre and velocity set: the
// inertia tensor about the centre of mass, I = sum m_k (|r_k|^2 1 - r_k r_k^T) + sum (2/5) m_k
// (L_k/2)^2 1, its principal frame (moments and orientation), the body-frame offsets q_k = R_0^T
// r_k, the angular momentum L = sum m_k r_k x (v_k - V) + sum (2/5) m_k (L_k/2)^2 omega_k and
// omega.
void set_rotation(RigidBody<3>& body, const SoilMembers<3>& soil);

} // namespace mpslab::dem
