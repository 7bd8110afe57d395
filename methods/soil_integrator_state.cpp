// The soil integrator's faults and state (soil_integrator.hpp): the checks after every sub-step
// (finite values, the overlap bound), naming the member and its partner, and the checkpoint form.
#include "methods/soil_integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpslab::dem {

template <int D>
std::string SoilIntegrator<D>::describe_member(std::size_t k) const {
  const RigidBody<D>& body = bodies_[soil_.body[k]];
  return "soil particle " + std::to_string(cloud_index_[k]) + " (body " +
         std::to_string(soil_.body[k]) +
         (body.group >= 0 ? ", rigid group " + std::to_string(body.group)
                          : std::string(", free grain")) +
         ")";
}

template <int D>
void SoilIntegrator<D>::check_finite(double t) const {
  for (const RigidBody<D>& body : bodies_) {
    bool finite = body.centre.allFinite() && body.velocity.allFinite();
    if constexpr (D == 2)
      finite = finite && std::isfinite(body.angle) && std::isfinite(body.angular_velocity);
    else
      finite = finite && body.orientation.coeffs().allFinite() &&
               body.angular_momentum.allFinite() && body.angular_velocity.allFinite();
    if (!finite)
      throw std::runtime_error("DEM: non-finite position or velocity of " +
                               describe_member(body.members.front()) +
                               " at t = " + std::to_string(t) + " s");
  }
}

namespace {

std::string wall_name(TankWall wall) {
  switch (wall) {
  case TankWall::left:
    return "the left wall";
  case TankWall::right:
    return "the right wall";
  case TankWall::floor:
    return "the floor";
  case TankWall::front:
    return "the front wall (z = 0)";
  case TankWall::back:
    return "the back wall (z = depth)";
  }
  return "a wall";
}

} // namespace

template <int D>
void SoilIntegrator<D>::check_overlap(const ContactStatistics& stats) const {
  const std::string when = " at t = " + std::to_string(time_) + " s";
  if (stats.max_relative_overlap > params_.max_overlap_fraction) {
    const long j = stats.worst_partner;
    const std::string partner =
        j >= 0 ? describe_member(static_cast<std::size_t>(j)) : wall_name(static_cast<TankWall>(j));
    throw std::runtime_error(
        "DEM: overlap of " + std::to_string(100.0 * stats.max_relative_overlap) +
        " % of the diameter between " + describe_member(stats.worst_member) + " and " + partner +
        when + " exceeds max_overlap_fraction = " + std::to_string(params_.max_overlap_fraction));
  }
}

// One field list for both directions (Archive = StateWriter with const state, StateReader
// otherwise).
template <int D>
template <class Archive, class Integrator>
void SoilIntegrator<D>::serialize(Archive& a, Integrator& s) {
  std::size_t n = s.bodies_.size();
  a.io(n);
  if constexpr (!std::is_const_v<Integrator>)
    s.bodies_.resize(n);
  for (auto& b : s.bodies_) {
    if constexpr (D == 2)
      a.io(b.group, b.members, b.body_offset, b.mass, b.inertia, b.centre, b.velocity, b.angle,
           b.angular_velocity);
    else
      a.io(b.group, b.members, b.body_offset, b.mass, b.principal_inertia, b.centre, b.velocity,
           b.orientation.coeffs(), b.angular_momentum, b.angular_velocity);
  }
  a.io(s.soil_.position, s.soil_.velocity, s.soil_.angular_velocity, s.soil_.diameter, s.soil_.mass,
       s.soil_.body);
  a.io(s.cloud_index_);
  for (auto* loads : {&s.contact_load_, &s.hydrodynamic_load_, &s.mean_contact_load_}) {
    std::size_t m = loads->size();
    a.io(m);
    if constexpr (!std::is_const_v<Integrator>)
      loads->resize(m);
    for (auto& l : *loads)
      a.io(l.force, l.torque);
  }
  a.io(s.contact_duration_, s.dt_dem_, s.last_substep_, s.time_, s.max_overlap_,
       s.max_relative_overlap_);
  a.io(s.substeps_, s.contacts_started_);
}

template <int D>
void SoilIntegrator<D>::save(StateWriter& out) const {
  serialize(out, *this);
  contacts_.save(out);
}

template <int D>
void SoilIntegrator<D>::load(StateReader& in) {
  serialize(in, *this);
  contacts_.load(in);
}

template std::string SoilIntegrator<2>::describe_member(std::size_t) const;
template void SoilIntegrator<2>::check_finite(double) const;
template void SoilIntegrator<2>::check_overlap(const ContactStatistics&) const;
template void SoilIntegrator<2>::save(StateWriter&) const;
template void SoilIntegrator<2>::load(StateReader&);
template std::string SoilIntegrator<3>::describe_member(std::size_t) const;
template void SoilIntegrator<3>::check_finite(double) const;
template void SoilIntegrator<3>::check_overlap(const ContactStatistics&) const;
template void SoilIntegrator<3>::save(StateWriter&) const;
template void SoilIntegrator<3>::load(StateReader&);

} // namespace mpslab::dem
