// Rigid bodies of soil members: construction, placement of members, loads and integration
// (rigid_groups.hpp), for D = 2 and 3.
#include "methods/rigid_groups.hpp"

#include "methods/rigid_rotation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace mpslab::dem {

namespace {

Vec<2> rotate(double angle, const Vec<2>& q) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec<2>(c * q.x() - s * q.y(), s * q.x() + c * q.y());
}

// cos and sin of the body's angle; a body of one member (a DEM grain) has it at its centre, offset
// zero, and needs neither (the DEM sub-steps place each grain 2-3 times: the trigonometry was 1 %
// of a seed-case run).
std::pair<double, double> rotation_of(const RigidBody<2>& body) {
  if (body.members.size() == 1)
    return {1.0, 0.0};
  return {std::cos(body.angle), std::sin(body.angle)};
}

// The members' current offsets R q_k (3-D); a body of one member has offset zero.
std::vector<Vec<3>> world_offsets(const RigidBody<3>& body) {
  if (body.members.size() == 1)
    return {Vec<3>::Zero()};
  const Eigen::Matrix3d R = body.rotation();
  std::vector<Vec<3>> offsets;
  offsets.reserve(body.members.size());
  for (const Vec<3>& q : body.body_offset)
    offsets.emplace_back(R * q);
  return offsets;
}

} // namespace

template <int D>
Vec<D> RigidBody<D>::offset(std::size_t k) const {
  if constexpr (D == 2)
    return rotate(this->angle, body_offset[k]);
  else
    return this->orientation * body_offset[k];
}

template <int D>
double RigidBody<D>::radius(const SoilMembers<D>& soil) const {
  double r = 0.0;
  for (std::size_t k = 0; k < members.size(); ++k)
    r = std::max(r, body_offset[k].norm() + 0.5 * soil.diameter[members[k]]);
  return r;
}

template <int D>
RigidBody<D> make_rigid_body(int group, std::vector<std::size_t> members,
                             const SoilMembers<D>& soil) {
  if (members.empty())
    throw std::invalid_argument("a rigid body needs at least one member");
  RigidBody<D> body;
  body.group = group;
  body.members = std::move(members);
  Vec<D> moment = Vec<D>::Zero(), momentum = Vec<D>::Zero();
  for (std::size_t m : body.members) {
    body.mass += soil.mass[m];
    moment += soil.mass[m] * soil.position[m];
    momentum += soil.mass[m] * soil.velocity[m];
  }
  body.centre = moment / body.mass;
  body.velocity = momentum / body.mass;
  if constexpr (D == 2) {
    double angular_momentum = 0.0;
    for (std::size_t m : body.members) {
      const Vec<2> q =
          body.members.size() == 1 ? Vec<2>::Zero() : Vec<2>(soil.position[m] - body.centre);
      const double disc = soil.mass[m] * soil.diameter[m] * soil.diameter[m] / 8.0;
      body.body_offset.push_back(q);
      body.inertia += soil.mass[m] * q.squaredNorm() + disc;
      angular_momentum += soil.mass[m] * cross(q, soil.velocity[m] - body.velocity) +
                          disc * soil.angular_velocity[m];
    }
    if (body.members.size() == 1)
      body.centre = soil.position[body.members.front()];
    body.angular_velocity = angular_momentum / body.inertia;
  } else {
    if (body.members.size() == 1)
      body.centre = soil.position[body.members.front()];
    set_rotation(body, soil);
  }
  return body;
}

template <int D>
void set_member_velocities(const RigidBody<D>& body, SoilMembers<D>& soil) {
  if constexpr (D == 2) {
    const auto [c, s] = rotation_of(body);
    for (std::size_t k = 0; k < body.members.size(); ++k) {
      const std::size_t m = body.members[k];
      const Vec<2>& q = body.body_offset[k];
      const Vec<2> offset(c * q.x() - s * q.y(), s * q.x() + c * q.y());
      soil.velocity[m] = body.velocity + cross(body.angular_velocity, offset);
      soil.angular_velocity[m] = body.angular_velocity;
    }
  } else {
    const std::vector<Vec<3>> offsets = world_offsets(body);
    for (std::size_t k = 0; k < body.members.size(); ++k) {
      const std::size_t m = body.members[k];
      soil.velocity[m] = body.velocity + body.angular_velocity.cross(offsets[k]);
      soil.angular_velocity[m] = body.angular_velocity;
    }
  }
}

template <int D>
void place_members(const RigidBody<D>& body, SoilMembers<D>& soil) {
  if constexpr (D == 2) {
    const auto [c, s] = rotation_of(body);
    for (std::size_t k = 0; k < body.members.size(); ++k) {
      const Vec<2>& q = body.body_offset[k];
      soil.position[body.members[k]] =
          body.centre + Vec<2>(c * q.x() - s * q.y(), s * q.x() + c * q.y());
    }
  } else {
    const std::vector<Vec<3>> offsets = world_offsets(body);
    for (std::size_t k = 0; k < body.members.size(); ++k)
      soil.position[body.members[k]] = body.centre + offsets[k];
  }
  set_member_velocities(body, soil);
}

template <int D>
BodyLoad<D> member_acceleration_load(const RigidBody<D>& body, const SoilMembers<D>& soil,
                                     std::type_identity_t<std::span<const Vec<D>>> acceleration) {
  BodyLoad<D> load;
  for (std::size_t k = 0; k < body.members.size(); ++k) {
    const std::size_t m = body.members[k];
    const Vec<D> f = soil.mass[m] * acceleration[m];
    load.force += f;
    load.torque += cross(body.offset(k), f);
  }
  return load;
}

template <int D>
void kick(RigidBody<D>& body, const BodyLoad<D>& load, double dt) {
  body.velocity += (dt / body.mass) * load.force;
  if constexpr (D == 2) {
    body.angular_velocity += (dt / body.inertia) * load.torque;
  } else {
    body.angular_momentum += dt * load.torque;
    body.angular_velocity =
        angular_velocity(body.orientation, body.principal_inertia, body.angular_momentum);
  }
}

template <int D>
void drift(RigidBody<D>& body, double dt) {
  body.centre += dt * body.velocity;
  if constexpr (D == 2) {
    body.angle += dt * body.angular_velocity;
  } else {
    free_rotation(body.orientation, body.principal_inertia, body.angular_momentum, dt);
    body.angular_velocity =
        angular_velocity(body.orientation, body.principal_inertia, body.angular_momentum);
  }
}

template <int D>
void stop(RigidBody<D>& body) {
  body.velocity.setZero();
  if constexpr (D == 2) {
    body.angular_velocity = 0.0;
  } else {
    body.angular_momentum.setZero();
    body.angular_velocity.setZero();
  }
}

template <int D>
ContactMasses contact_masses(const RigidBody<D>& body, const SoilMembers<D>& soil) {
  double normal_arm2 = 0.0, tangential_arm2 = 0.0;
  for (std::size_t k = 0; k < body.members.size(); ++k) {
    const double q = body.body_offset[k].norm();
    normal_arm2 = std::max(normal_arm2, q * q);
    const double rim = q + 0.5 * soil.diameter[body.members[k]];
    tangential_arm2 = std::max(tangential_arm2, rim * rim);
  }
  double smallest_inertia = 0.0;
  if constexpr (D == 2)
    smallest_inertia = body.inertia;
  else
    smallest_inertia = body.principal_inertia.minCoeff();
  return {1.0 / (1.0 / body.mass + normal_arm2 / smallest_inertia),
          1.0 / (1.0 / body.mass + tangential_arm2 / smallest_inertia)};
}

template <int D>
double kinetic_energy(const RigidBody<D>& body) {
  if constexpr (D == 2)
    return 0.5 * (body.mass * body.velocity.squaredNorm() +
                  body.inertia * body.angular_velocity * body.angular_velocity);
  else
    return 0.5 * (body.mass * body.velocity.squaredNorm() +
                  body.angular_momentum.dot(body.angular_velocity));
}

template struct RigidBody<2>;
template RigidBody<2> make_rigid_body<2>(int, std::vector<std::size_t>, const SoilMembers<2>&);
template void place_members<2>(const RigidBody<2>&, SoilMembers<2>&);
template void set_member_velocities<2>(const RigidBody<2>&, SoilMembers<2>&);
template BodyLoad<2> member_acceleration_load<2>(const RigidBody<2>&, const SoilMembers<2>&,
                                                 std::span<const Vec<2>>);
template void kick<2>(RigidBody<2>&, const BodyLoad<2>&, double);
template void drift<2>(RigidBody<2>&, double);
template void stop<2>(RigidBody<2>&);
template ContactMasses contact_masses<2>(const RigidBody<2>&, const SoilMembers<2>&);
template double kinetic_energy<2>(const RigidBody<2>&);

template struct RigidBody<3>;
template RigidBody<3> make_rigid_body<3>(int, std::vector<std::size_t>, const SoilMembers<3>&);
template void place_members<3>(const RigidBody<3>&, SoilMembers<3>&);
template void set_member_velocities<3>(const RigidBody<3>&, SoilMembers<3>&);
template BodyLoad<3> member_acceleration_load<3>(const RigidBody<3>&, const SoilMembers<3>&,
                                                 std::span<const Vec<3>>);
template void kick<3>(RigidBody<3>&, const BodyLoad<3>&, double);
template void drift<3>(RigidBody<3>&, double);
template void stop<3>(RigidBody<3>&);
template ContactMasses contact_masses<3>(const RigidBody<3>&, const SoilMembers<3>&);
template double kinetic_energy<3>(const RigidBody<3>&);

} // namespace mpslab::dem
