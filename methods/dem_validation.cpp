// Checks before a DEM run (dem_validation.hpp).
#include "methods/dem_validation.hpp"

#include "methods/restitution.hpp"
#include "operators/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mpslab {

namespace {

void require(bool ok, const std::string& message) {
  if (!ok)
    throw std::invalid_argument("DEM: " + message);
}

void validate_law(const ContactLaw& law, const std::string& name) {
  require(law.normal_stiffness > 0.0, name + ".normal_stiffness (k_n) must be > 0");
  require(law.k_t() >= 0.0, name + ".tangential_stiffness (k_t) must be >= 0");
  require(law.restitution > 0.0 && law.restitution <= 1.0,
          name + ".restitution (e) must be in (0, 1]");
  require(law.friction >= 0.0, name + ".friction (mu) must be >= 0");
  require(law.rolling_friction >= 0.0, name + ".rolling_friction (mu_r) must be >= 0");
}

std::string particle(std::span<const std::size_t> cloud_index, std::size_t k) {
  return "soil particle " + std::to_string(cloud_index[k]);
}

} // namespace

void validate_dem_parameters(const DemParameters& params, double tank_width) {
  validate_law(params.soil_soil, "soil_soil");
  validate_law(params.soil_wall, "soil_wall");
  require(params.dt_fraction > 0.0 && params.dt_fraction <= DemParameters::max_dt_fraction,
          "dt_fraction = " + std::to_string(params.dt_fraction) +
              " cannot resolve the contact (must be in (0, " +
              std::to_string(DemParameters::max_dt_fraction) + "] of t_c)");
  require(params.max_overlap_fraction > 0.0, "max_overlap_fraction must be > 0");
  require(params.initial_overlap_tolerance >= 0.0, "initial_overlap_tolerance must be >= 0");
  require(params.neighbour_skin > 0.0, "neighbour_skin must be > 0");
  require(tank_width > 0.0, "tank width must be > 0");
}

void validate_initial_soil(const SoilMembers& soil, std::span<const RigidBody> bodies,
                           std::span<const std::size_t> cloud_index, const DemParameters& params,
                           double tank_width) {
  for (std::size_t k = 0; k < soil.size(); ++k) {
    require(soil.diameter[k] > 0.0 && soil.mass[k] > 0.0,
            particle(cloud_index, k) + " needs a positive diameter and density");
    require(soil.position[k].allFinite() && soil.velocity[k].allFinite() &&
                std::isfinite(soil.angular_velocity[k]),
            particle(cloud_index, k) + " has a non-finite position or velocity");
  }
  for (const RigidBody& body : bodies) {
    const std::string name = body.group < 0 ? particle(cloud_index, body.members.front())
                                            : "rigid group " + std::to_string(body.group);
    require(body.group < 0 || body.members.size() > 1,
            name + " has a single member (a group needs at least two)");
    require(2.0 * body.radius(soil) <= tank_width,
            name + " (" + std::to_string(2.0 * body.radius(soil)) +
                " m across) is larger than the tank (W = " + std::to_string(tank_width) + " m)");
  }
  const double tol = params.initial_overlap_tolerance;
  for (std::size_t k = 0; k < soil.size(); ++k) {
    const double r = 0.5 * soil.diameter[k];
    const Vec<2>& x = soil.position[k];
    const double wall_overlap = std::max({r - x.x(), r - (tank_width - x.x()), r - x.y()});
    require(wall_overlap <= tol * soil.diameter[k], particle(cloud_index, k) +
                                                        " overlaps a tank wall at start by " +
                                                        std::to_string(wall_overlap) + " m");
  }
  const auto touching = [](double a, double b) { return 0.5 * (a + b); };
  CellGridSearch<2, decltype(touching)> search(soil.position, soil.diameter, touching);
  for (std::size_t i = 0; i < soil.size(); ++i)
    search.for_each_neighbour(i, [&](std::size_t j, const Vec<2>&, double dist) {
      if (j < i || soil.body[i] == soil.body[j])
        return;
      const double overlap = 0.5 * (soil.diameter[i] + soil.diameter[j]) - dist;
      require(overlap <= tol * std::min(soil.diameter[i], soil.diameter[j]),
              particle(cloud_index, i) + " and " + particle(cloud_index, j) +
                  " overlap at start by " + std::to_string(overlap) +
                  " m (expected grains that at most touch)");
    });
}

double stiffest_contact_duration(std::span<const RigidBody> bodies, const DemParameters& params) {
  double lightest = std::numeric_limits<double>::infinity(), second = lightest;
  for (const RigidBody& body : bodies) {
    if (body.mass < lightest) {
      second = lightest;
      lightest = body.mass;
    } else {
      second = std::min(second, body.mass);
    }
  }
  double t_c = std::numeric_limits<double>::infinity();
  if (bodies.empty())
    return t_c;
  t_c = std::numbers::pi * std::sqrt(lightest / params.soil_wall.normal_stiffness);
  if (bodies.size() > 1) {
    const double m_star = lightest * second / (lightest + second);
    t_c = std::min(t_c, std::numbers::pi * std::sqrt(m_star / params.soil_soil.normal_stiffness));
  }
  return t_c;
}

void validate_contact_resolution(std::span<const RigidBody> bodies, const DemParameters& params,
                                 double dt) {
  if (bodies.empty())
    return;
  double lightest = std::numeric_limits<double>::infinity();
  for (const RigidBody& body : bodies)
    lightest = std::min(lightest, body.mass);
  const auto check = [&](const ContactLaw& law, double m_star, const std::string& name) {
    const double zeta = damping_ratio_for_restitution(law.restitution);
    const double rate = 2.0 * zeta * std::sqrt(law.normal_stiffness / m_star) * dt;
    require(rate < 1.0, "the DEM step " + std::to_string(dt) + " s cannot resolve the " + name +
                            " contact damping (2 zeta w0 dt = " + std::to_string(rate) +
                            " >= 1): raise the restitution or lower dt_fraction");
  };
  check(params.soil_wall, lightest, "soil-wall");
  if (bodies.size() > 1)
    check(params.soil_soil, 0.5 * lightest, "soil-soil");
}

} // namespace mpslab
