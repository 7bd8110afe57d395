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
#include <utility>
#include <vector>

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

namespace dem {

template <int D>
void validate_initial_soil(const SoilMembers<D>& soil, std::span<const RigidBody<D>> bodies,
                           std::span<const std::size_t> cloud_index, const DemParameters& params,
                           double tank_width, double depth) {
  for (std::size_t k = 0; k < soil.size(); ++k) {
    require(soil.diameter[k] > 0.0 && soil.mass[k] > 0.0,
            particle(cloud_index, k) + " needs a positive diameter and density");
    bool spin_finite = true;
    if constexpr (D == 2)
      spin_finite = std::isfinite(soil.angular_velocity[k]);
    else
      spin_finite = soil.angular_velocity[k].allFinite();
    require(soil.position[k].allFinite() && soil.velocity[k].allFinite() && spin_finite,
            particle(cloud_index, k) + " has a non-finite position or velocity");
  }
  for (const RigidBody<D>& body : bodies) {
    const std::string name = body.group < 0 ? particle(cloud_index, body.members.front())
                                            : "rigid group " + std::to_string(body.group);
    require(body.group < 0 || body.members.size() > 1,
            name + " has a single member (a group needs at least two)");
    require(2.0 * body.radius(soil) <= tank_width,
            name + " (" + std::to_string(2.0 * body.radius(soil)) +
                " m across) is larger than the tank (W = " + std::to_string(tank_width) + " m)");
    require(D == 2 || 2.0 * body.radius(soil) <= depth,
            name + " (" + std::to_string(2.0 * body.radius(soil)) +
                " m across) is deeper than the tank (depth = " + std::to_string(depth) + " m)");
  }
  const double tol = params.initial_overlap_tolerance;
  for (std::size_t k = 0; k < soil.size(); ++k) {
    const double r = 0.5 * soil.diameter[k];
    const Vec<D>& x = soil.position[k];
    double wall_overlap = std::max({r - x.x(), r - (tank_width - x.x()), r - x.y()});
    if constexpr (D == 3)
      wall_overlap = std::max({wall_overlap, r - x.z(), r - (depth - x.z())});
    require(wall_overlap <= tol * soil.diameter[k], particle(cloud_index, k) +
                                                        " overlaps a tank wall at start by " +
                                                        std::to_string(wall_overlap) + " m");
  }
  const auto touching = [](double a, double b) { return 0.5 * (a + b); };
  CellGridSearch<D, decltype(touching)> search(soil.position, soil.diameter, touching);
  for (std::size_t i = 0; i < soil.size(); ++i)
    search.for_each_neighbour(i, [&](std::size_t j, const Vec<D>&, double dist) {
      if (j < i || soil.body[i] == soil.body[j])
        return;
      const double overlap = 0.5 * (soil.diameter[i] + soil.diameter[j]) - dist;
      require(overlap <= tol * std::min(soil.diameter[i], soil.diameter[j]),
              particle(cloud_index, i) + " and " + particle(cloud_index, j) +
                  " overlap at start by " + std::to_string(overlap) +
                  " m (expected grains that at most touch)");
    });
}

namespace {

// The two smallest values of a list (the second is +inf for a list of one).
std::pair<double, double> two_smallest(const std::vector<double>& values) {
  double first = std::numeric_limits<double>::infinity(), second = first;
  for (double v : values) {
    if (v < first) {
      second = first;
      first = v;
    } else {
      second = std::min(second, v);
    }
  }
  return {first, second};
}

double reduced(double a, double b) {
  return std::isfinite(b) ? a * b / (a + b) : a;
}

// The lightest pairs a contact law can see: (body mass, apparent normal mass, apparent tangential
// mass) of the reduced pair, for the soil-wall law (one body) or the soil-soil law (two bodies).
struct PairMasses {
  double body = 0.0, normal = 0.0, tangential = 0.0;
};

template <int D>
std::pair<PairMasses, PairMasses> lightest_pairs(std::span<const RigidBody<D>> bodies,
                                                 const SoilMembers<D>& soil) {
  std::vector<double> body, normal, tangential;
  for (const RigidBody<D>& b : bodies) {
    const ContactMasses m = contact_masses(b, soil);
    body.push_back(b.mass);
    normal.push_back(m.normal);
    tangential.push_back(m.tangential);
  }
  const auto [b1, b2] = two_smallest(body);
  const auto [n1, n2] = two_smallest(normal);
  const auto [t1, t2] = two_smallest(tangential);
  return {{b1, n1, t1}, {reduced(b1, b2), reduced(n1, n2), reduced(t1, t2)}};
}

// The highest contact frequency of one law on the lightest pair, sqrt(k / m) over the normal and
// the tangential spring.
double highest_frequency(const ContactLaw& law, const PairMasses& m) {
  return std::sqrt(std::max(law.normal_stiffness / m.normal, law.k_t() / m.tangential));
}

} // namespace

template <int D>
double stiffest_contact_duration(std::span<const RigidBody<D>> bodies, const SoilMembers<D>& soil,
                                 const DemParameters& params) {
  if (bodies.empty())
    return std::numeric_limits<double>::infinity();
  const auto [wall, pair] = lightest_pairs(bodies, soil);
  double omega = highest_frequency(params.soil_wall, wall);
  if (bodies.size() > 1)
    omega = std::max(omega, highest_frequency(params.soil_soil, pair));
  return std::numbers::pi / omega;
}

template <int D>
void validate_contact_resolution(std::span<const RigidBody<D>> bodies, const SoilMembers<D>& soil,
                                 const DemParameters& params, double dt) {
  if (bodies.empty())
    return;
  const auto [wall, pair] = lightest_pairs(bodies, soil);
  // The dashpot c = 2 zeta sqrt(m* k) is sized on the bodies' masses (dem_parameters.hpp); on the
  // apparent mass m_a it removes c dt / m_a of the relative speed per step.
  const auto check = [&](const ContactLaw& law, const PairMasses& m, const std::string& name) {
    const double zeta = damping_ratio_for_restitution(law.restitution);
    const double rate = std::max(2.0 * zeta * std::sqrt(m.body * law.normal_stiffness) / m.normal,
                                 2.0 * zeta * std::sqrt(m.body * law.k_t()) / m.tangential) *
                        dt;
    require(rate < 1.0, "the DEM step " + std::to_string(dt) + " s cannot resolve the " + name +
                            " contact damping (c dt / m = " + std::to_string(rate) +
                            " >= 1): raise the restitution or lower dt_fraction");
  };
  check(params.soil_wall, wall, "soil-wall");
  if (bodies.size() > 1)
    check(params.soil_soil, pair, "soil-soil");
}

template void validate_initial_soil<2>(const SoilMembers<2>&, std::span<const RigidBody<2>>,
                                       std::span<const std::size_t>, const DemParameters&, double,
                                       double);
template double stiffest_contact_duration<2>(std::span<const RigidBody<2>>, const SoilMembers<2>&,
                                             const DemParameters&);
template void validate_contact_resolution<2>(std::span<const RigidBody<2>>, const SoilMembers<2>&,
                                             const DemParameters&, double);
template void validate_initial_soil<3>(const SoilMembers<3>&, std::span<const RigidBody<3>>,
                                       std::span<const std::size_t>, const DemParameters&, double,
                                       double);
template double stiffest_contact_duration<3>(std::span<const RigidBody<3>>, const SoilMembers<3>&,
                                             const DemParameters&);
template void validate_contact_resolution<3>(std::span<const RigidBody<3>>, const SoilMembers<3>&,
                                             const DemParameters&, double);

} // namespace dem

} // namespace mpslab
