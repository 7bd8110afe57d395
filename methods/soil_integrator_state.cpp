// The soil integrator's faults and state (soil_integrator.hpp): the checks after every sub-step
// (finite values, the overlap bound), naming the member and its partner, and the checkpoint form.
#include "methods/soil_integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpslab {

std::string SoilIntegrator::describe_member(std::size_t k) const {
  const RigidBody& body = bodies_[soil_.body[k]];
  return "soil particle " + std::to_string(cloud_index_[k]) + " (body " +
         std::to_string(soil_.body[k]) +
         (body.group >= 0 ? ", rigid group " + std::to_string(body.group)
                          : std::string(", free grain")) +
         ")";
}

void SoilIntegrator::check_finite(double t) const {
  for (const RigidBody& body : bodies_) {
    const bool finite = body.centre.allFinite() && body.velocity.allFinite() &&
                        std::isfinite(body.angle) && std::isfinite(body.angular_velocity);
    if (!finite)
      throw std::runtime_error("DEM: non-finite position or velocity of " +
                               describe_member(body.members.front()) +
                               " at t = " + std::to_string(t) + " s");
  }
}

void SoilIntegrator::check_overlap(const ContactStatistics& stats) const {
  const std::string when = " at t = " + std::to_string(time_) + " s";
  if (stats.max_relative_overlap > params_.max_overlap_fraction) {
    const long j = stats.worst_partner;
    const std::string partner =
        j >= 0 ? describe_member(static_cast<std::size_t>(j))
               : (j == static_cast<long>(TankWall::left)
                      ? "the left wall"
                      : (j == static_cast<long>(TankWall::right) ? "the right wall" : "the floor"));
    throw std::runtime_error(
        "DEM: overlap of " + std::to_string(100.0 * stats.max_relative_overlap) +
        " % of the diameter between " + describe_member(stats.worst_member) + " and " + partner +
        when + " exceeds max_overlap_fraction = " + std::to_string(params_.max_overlap_fraction));
  }
}

// One field list for both directions (Archive = StateWriter with const state, StateReader
// otherwise).
template <class Archive, class Integrator>
void SoilIntegrator::serialize(Archive& a, Integrator& s) {
  std::size_t n = s.bodies_.size();
  a.io(n);
  if constexpr (!std::is_const_v<Integrator>)
    s.bodies_.resize(n);
  for (auto& b : s.bodies_)
    a.io(b.group, b.members, b.body_offset, b.mass, b.inertia, b.centre, b.velocity, b.angle,
         b.angular_velocity);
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

void SoilIntegrator::save(StateWriter& out) const {
  serialize(out, *this);
  contacts_.save(out);
}

void SoilIntegrator::load(StateReader& in) {
  serialize(in, *this);
  contacts_.load(in);
}

} // namespace mpslab
