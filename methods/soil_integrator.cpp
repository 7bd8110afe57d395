// Soil integrator: bodies from the cloud, velocity-Verlet sub-cycling with DEM contacts
// (soil_integrator.hpp).
#include "methods/soil_integrator.hpp"

#include "methods/dem_validation.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace mpslab::dem {

namespace {

const DemParameters& validated(const DemParameters& params, double tank_width, int dimension,
                               double depth) {
  validate_dem_parameters(params, tank_width);
  if (dimension == 3 && !(depth > 0.0))
    throw std::invalid_argument("DEM: tank depth must be > 0 in 3-D");
  return params;
}

} // namespace

template <int D>
SoilIntegrator<D>::SoilIntegrator(const ParticleCloud<D>& cloud, const DemParameters& params,
                                  double tank_width, double depth)
    : params_(validated(params, tank_width, D, depth)), tank_width_(tank_width), depth_(depth),
      contacts_(params, tank_width, depth) {
  std::vector<std::vector<std::size_t>> body_members;
  std::vector<int> body_group;
  std::map<int, std::size_t>
      group_body; // group id -> body index, bodies in order of their first member
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    if (cloud.kind[p] != ParticleKind::soil) {
      if (cloud.group[p] != -1)
        throw std::invalid_argument("DEM: particle " + std::to_string(p) + " of kind " +
                                    std::string(to_string(cloud.kind[p])) +
                                    " has a rigid-group id (" + std::to_string(cloud.group[p]) +
                                    "); only soil particles may");
      continue;
    }
    const int g = cloud.group[p];
    if (g < -1)
      throw std::invalid_argument("DEM: soil particle " + std::to_string(p) + " has group id " +
                                  std::to_string(g) + " (-1 = free grain, >= 0 = group)");
    const std::size_t k = cloud_index_.size();
    cloud_index_.push_back(p);
    soil_.position.push_back(cloud.position[p]);
    soil_.velocity.push_back(cloud.velocity[p]);
    soil_.angular_velocity.push_back(cloud.angular_velocity[p]);
    soil_.diameter.push_back(cloud.diameter[p]);
    soil_.mass.push_back(cloud.mass(p));
    if (g < 0 || !group_body.contains(g)) {
      if (g >= 0)
        group_body[g] = body_members.size();
      body_members.emplace_back();
      body_group.push_back(g);
    }
    const std::size_t b = g < 0 ? body_members.size() - 1 : group_body[g];
    soil_.body.push_back(b);
    body_members[b].push_back(k);
  }
  for (std::size_t b = 0; b < body_members.size(); ++b)
    bodies_.push_back(make_rigid_body(body_group[b], std::move(body_members[b]), soil_));
  validate_initial_soil<D>(soil_, bodies_, cloud_index_, params_, tank_width_, depth_);
  contact_duration_ = stiffest_contact_duration<D>(bodies_, soil_, params_);
  dt_dem_ = params_.dt_fraction * contact_duration_;
  validate_contact_resolution<D>(bodies_, soil_, params_, dt_dem_);
  for (const RigidBody<D>& body : bodies_)
    set_member_velocities(body, soil_);
  hydrodynamic_load_.assign(bodies_.size(), BodyLoad<D>{});
  mean_contact_load_.assign(bodies_.size(), BodyLoad<D>{});
  const ContactStatistics stats = contacts_.evaluate(soil_, bodies_, 0.0, contact_load_);
  max_overlap_ = stats.max_overlap;
  max_relative_overlap_ = stats.max_relative_overlap;
}

template <int D>
void SoilIntegrator<D>::refresh_cloud_index(const ParticleCloud<D>& cloud) {
  std::size_t k = 0;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    if (cloud.kind[p] != ParticleKind::soil)
      continue;
    if (k == cloud_index_.size())
      throw std::invalid_argument("DEM: the cloud has gained soil particles");
    cloud_index_[k++] = p;
  }
  if (k != cloud_index_.size())
    throw std::invalid_argument("DEM: the cloud has lost soil particles (" + std::to_string(k) +
                                " of " + std::to_string(cloud_index_.size()) + " left)");
}

template <int D>
void SoilIntegrator<D>::advance(ParticleCloud<D>& cloud,
                                std::span<const Vec<D>> hydrodynamic_acceleration, double dt_mps) {
  if (hydrodynamic_acceleration.size() != cloud.size())
    throw std::invalid_argument("DEM: one hydrodynamic acceleration per cloud particle expected");
  if (!(dt_mps > 0.0) || !std::isfinite(dt_mps))
    throw std::invalid_argument("DEM: dt must be > 0");
  refresh_cloud_index(cloud);
  std::vector<Vec<D>> acceleration(soil_.size());
  for (std::size_t k = 0; k < soil_.size(); ++k)
    acceleration[k] = hydrodynamic_acceleration[cloud_index_[k]];
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    hydrodynamic_load_[b] = member_acceleration_load(bodies_[b], soil_, acceleration);

  mean_contact_load_.assign(bodies_.size(), BodyLoad<D>{});
  if (fixed_) {
    last_substep_ = dt_mps;
    time_ += dt_mps;
  } else {
    const auto steps =
        static_cast<std::size_t>(std::max(1.0, std::ceil(dt_mps / dt_dem_ * (1.0 - 1e-12))));
    const double h = dt_mps / static_cast<double>(steps);
    for (std::size_t s = 0; s < steps && !(stop_ && *stop_); ++s)
      substep(h);
    for (BodyLoad<D>& load : mean_contact_load_) {
      load.force /= static_cast<double>(steps);
      load.torque /= static_cast<double>(steps);
    }
    last_substep_ = h;
  }

  for (std::size_t k = 0; k < soil_.size(); ++k) {
    const std::size_t p = cloud_index_[k];
    cloud.position[p] = soil_.position[k];
    cloud.velocity[p] = soil_.velocity[k];
    cloud.angular_velocity[p] = soil_.angular_velocity[k];
  }
}

template <int D>
void SoilIntegrator<D>::substep(double h) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    RigidBody<D>& body = bodies_[b];
    BodyLoad<D> load = contact_load_[b];
    load += hydrodynamic_load_[b];
    kick(body, load, 0.5 * h);
    drift(body, h);
    // Members placed with the velocity at the end of the step, predicted with the old force.
    const RotationState<D> rotation = body;
    const Vec<D> velocity = body.velocity;
    kick(body, load, 0.5 * h);
    place_members(body, soil_);
    body.velocity = velocity;
    static_cast<RotationState<D>&>(body) = rotation;
  }
  check_finite(time_ + h);
  const ContactStatistics stats = contacts_.evaluate(soil_, bodies_, h, contact_load_);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    BodyLoad<D> load = contact_load_[b];
    load += hydrodynamic_load_[b];
    kick(bodies_[b], load, 0.5 * h);
    set_member_velocities(bodies_[b], soil_);
    mean_contact_load_[b] += contact_load_[b];
  }
  time_ += h;
  ++substeps_;
  contacts_started_ += stats.new_contacts;
  max_overlap_ = std::max(max_overlap_, stats.max_overlap);
  max_relative_overlap_ = std::max(max_relative_overlap_, stats.max_relative_overlap);
  check_finite(time_);
  check_overlap(stats);
}

template <int D>
void SoilIntegrator<D>::hold_fixed(bool fixed) {
  fixed_ = fixed;
  if (!fixed_)
    return;
  for (RigidBody<D>& body : bodies_) {
    stop(body);
    set_member_velocities(body, soil_);
  }
}

template <int D>
BodyLoad<D> SoilIntegrator<D>::total_hydrodynamic_load() const {
  BodyLoad<D> total;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    total.force += hydrodynamic_load_[b].force;
    total.torque +=
        hydrodynamic_load_[b].torque + cross(bodies_[b].centre, hydrodynamic_load_[b].force);
  }
  return total;
}

template <int D>
double SoilIntegrator<D>::total_mass() const {
  double m = 0.0;
  for (const RigidBody<D>& body : bodies_)
    m += body.mass;
  return m;
}

template <int D>
bool SoilIntegrator<D>::settle(ParticleCloud<D>& cloud, const Vec<D>& gravity, double duration,
                               const volatile std::sig_atomic_t* stop, double gate) {
  if (!(duration > 0.0))
    return true;
  const std::vector<Vec<D>> acceleration(cloud.size(), gravity);
  stop_ = stop;
  contacts_.set_left_wall(gate);
  advance(cloud, acceleration, duration);
  contacts_.set_left_wall(0.0);
  stop_ = nullptr;
  return !(stop && *stop);
}

template <int D>
double SoilIntegrator<D>::kinetic_energy() const {
  double e = 0.0;
  for (const RigidBody<D>& body : bodies_)
    e += dem::kinetic_energy(body);
  return e;
}

template <int D>
std::vector<SoilBodyRecord> SoilIntegrator<D>::body_records() const requires(D == 2) {
  std::vector<SoilBodyRecord> records;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody<D>& body = bodies_[b];
    records.push_back({b, body.group, body.centre.x(), body.centre.y(), body.angle,
                       body.velocity.x(), body.velocity.y(), body.angular_velocity,
                       hydrodynamic_load_[b].force, hydrodynamic_load_[b].torque,
                       mean_contact_load_[b].force, mean_contact_load_[b].torque});
  }
  return records;
}

template class SoilIntegrator<2>;
template class SoilIntegrator<3>;

} // namespace mpslab::dem
