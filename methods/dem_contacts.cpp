// Linear spring-dashpot contacts with Coulomb friction (formulas in dem_contacts.hpp).
#include "methods/dem_contacts.hpp"

#include "methods/restitution.hpp"
#include "operators/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace mpslab {

struct SpringDashpotContacts::PairGeometry {
  Vec<2> n, t;
  double overlap = 0.0;
  Vec<2> lever_i, lever_j;     // contact point minus the body centre, for i and j
  Vec<2> contact_velocity;     // v_c of i relative to j
  double relative_spin = 0.0;  // omega_i - omega_j
  double rolling_radius = 0.0; // R*
};

SpringDashpotContacts::SpringDashpotContacts(const DemParameters& params, double tank_width)
    : params_(params), tank_width_(tank_width),
      zeta_soil_(damping_ratio_for_restitution(params.soil_soil.restitution)),
      zeta_wall_(damping_ratio_for_restitution(params.soil_wall.restitution)) {}

void SpringDashpotContacts::rebuild_neighbour_pairs(const SoilMembers& soil) {
  double smallest = std::numeric_limits<double>::infinity();
  for (double L : soil.diameter)
    smallest = std::min(smallest, L);
  skin_ = params_.neighbour_skin * smallest;
  const double skin = skin_;
  const auto reach = [skin](double a, double b) { return 0.5 * (a + b) + skin; };
  CellGridSearch<2, decltype(reach)> search(soil.position, soil.diameter, reach);
  neighbour_pairs_.clear();
  for (std::size_t i = 0; i < soil.size(); ++i) {
    const std::size_t first = neighbour_pairs_.size();
    search.for_each_neighbour(i, [&](std::size_t j, const Vec<2>&, double) {
      if (j > i && soil.body[j] != soil.body[i])
        neighbour_pairs_.emplace_back(i, j);
    });
    std::sort(neighbour_pairs_.begin() + static_cast<long>(first), neighbour_pairs_.end());
  }
  reference_position_ = soil.position;
}

std::vector<DemContact> SpringDashpotContacts::candidates(const SoilMembers& soil) {
  // Verlet list: valid while no member has moved by more than half the skin since it was built.
  bool rebuild = reference_position_.size() != soil.size();
  for (std::size_t i = 0; i < soil.size() && !rebuild; ++i)
    rebuild = (soil.position[i] - reference_position_[i]).squaredNorm() > 0.25 * skin_ * skin_;
  if (rebuild)
    rebuild_neighbour_pairs(soil);
  std::vector<DemContact> found;
  std::size_t pair = 0;
  for (std::size_t i = 0; i < soil.size(); ++i) {
    const double r = 0.5 * soil.diameter[i];
    const Vec<2>& x = soil.position[i];
    // Partner codes in increasing order: floor (-3), right (-2), left (-1), then members j > i.
    if (x.y() < r)
      found.push_back({i, static_cast<long>(TankWall::floor)});
    if (tank_width_ - x.x() < r)
      found.push_back({i, static_cast<long>(TankWall::right)});
    if (x.x() - left_wall_ < r)
      found.push_back({i, static_cast<long>(TankWall::left)});
    for (; pair < neighbour_pairs_.size() && neighbour_pairs_[pair].first == i; ++pair) {
      const std::size_t j = neighbour_pairs_[pair].second;
      if (r + 0.5 * soil.diameter[j] - (soil.position[j] - x).norm() > 0.0) // overlap, as resolve()
        found.push_back({i, static_cast<long>(j)});
    }
  }
  return found;
}

void SpringDashpotContacts::resolve(const PairGeometry& g, const ContactLaw& law, double zeta,
                                    double reduced_mass, bool is_new, double dt, DemContact& c,
                                    BodyLoad& load_i, BodyLoad* load_j) const {
  const double k_n = law.normal_stiffness, k_t = law.k_t();
  const double c_n = 2.0 * zeta * std::sqrt(reduced_mass * k_n);
  const double c_t = 2.0 * zeta * std::sqrt(reduced_mass * k_t);
  const double approach = g.contact_velocity.dot(g.n);
  const double slide = g.contact_velocity.dot(g.t);
  // Damping impulse of a new contact from its onset (delta / approach ago) to the end of the kick
  // window.
  double onset = 1.0;
  if (is_new && dt > 0.0 && params_.onset_damping_correction && approach > 0.0)
    onset = (std::min(g.overlap / approach, dt) + 0.5 * dt) / dt;
  const double f_n = std::max(0.0, k_n * g.overlap + c_n * approach * onset);

  c.tangential_displacement += slide * dt;
  double f_t = -k_t * c.tangential_displacement - c_t * slide;
  if (std::abs(f_t) > law.friction * f_n) {
    f_t = std::copysign(law.friction * f_n, f_t);
    c.tangential_displacement = k_t > 0.0 ? -f_t / k_t : 0.0;
  }
  double rolling_torque = 0.0;
  if (law.rolling_friction > 0.0) {
    const double k_r = k_t * g.rolling_radius * g.rolling_radius;
    const double cap = law.rolling_friction * g.rolling_radius * f_n;
    c.rolling_angle += g.relative_spin * dt;
    rolling_torque = -k_r * c.rolling_angle;
    if (std::abs(rolling_torque) > cap) {
      rolling_torque = std::copysign(cap, rolling_torque);
      c.rolling_angle = k_r > 0.0 ? -rolling_torque / k_r : 0.0;
    }
  }
  c.overlap = g.overlap;
  c.normal_force = f_n;

  const Vec<2> force = -f_n * g.n + f_t * g.t;
  load_i.force += force;
  load_i.torque += cross(g.lever_i, force) + rolling_torque;
  if (load_j) {
    load_j->force -= force;
    load_j->torque += cross(g.lever_j, Vec<2>(-force)) - rolling_torque;
  }
}

ContactStatistics SpringDashpotContacts::evaluate(const SoilMembers& soil,
                                                  std::span<const RigidBody> bodies, double dt,
                                                  std::vector<BodyLoad>& contact_load) {
  contact_load.assign(bodies.size(), BodyLoad{});
  std::vector<DemContact> found = candidates(soil);
  ContactStatistics stats;
  std::size_t previous = 0;
  for (DemContact& c : found) {
    // Carry the history of a contact that was active at the previous evaluation (both lists are
    // sorted).
    const auto key = std::tie(c.i, c.partner);
    while (previous < contacts_.size() &&
           std::tie(contacts_[previous].i, contacts_[previous].partner) < key)
      ++previous;
    const bool is_new = !(previous < contacts_.size() &&
                          std::tie(contacts_[previous].i, contacts_[previous].partner) == key);
    if (!is_new) {
      c.tangential_displacement = contacts_[previous].tangential_displacement;
      c.rolling_angle = contacts_[previous].rolling_angle;
    }
    const std::size_t i = c.i;
    const RigidBody& body_i = bodies[soil.body[i]];
    const double r_i = 0.5 * soil.diameter[i];
    PairGeometry g;
    double smaller_diameter = soil.diameter[i];
    if (c.partner >= 0) {
      const std::size_t j = static_cast<std::size_t>(c.partner);
      const RigidBody& body_j = bodies[soil.body[j]];
      const double r_j = 0.5 * soil.diameter[j];
      const Vec<2> d = soil.position[j] - soil.position[i];
      const double dist = d.norm();
      g.n = d / dist;
      g.t = Vec<2>(-g.n.y(), g.n.x());
      g.overlap = r_i + r_j - dist;
      g.lever_i = soil.position[i] + r_i * g.n - body_i.centre;
      g.lever_j = soil.position[j] - r_j * g.n - body_j.centre;
      g.contact_velocity = soil.velocity[i] - soil.velocity[j] +
                           (soil.angular_velocity[i] * r_i + soil.angular_velocity[j] * r_j) * g.t;
      g.relative_spin = soil.angular_velocity[i] - soil.angular_velocity[j];
      g.rolling_radius = r_i * r_j / (r_i + r_j);
      smaller_diameter = std::min(smaller_diameter, soil.diameter[j]);
      const double m_star = body_i.mass * body_j.mass / (body_i.mass + body_j.mass);
      resolve(g, params_.soil_soil, zeta_soil_, m_star, is_new, dt, c, contact_load[soil.body[i]],
              &contact_load[soil.body[j]]);
    } else {
      const Vec<2>& x = soil.position[i];
      const auto wall = static_cast<TankWall>(c.partner);
      g.n = wall == TankWall::left
                ? Vec<2>(-1.0, 0.0)
                : (wall == TankWall::right ? Vec<2>(1.0, 0.0) : Vec<2>(0.0, -1.0));
      g.t = Vec<2>(-g.n.y(), g.n.x());
      const double distance = wall == TankWall::left
                                  ? x.x() - left_wall_
                                  : (wall == TankWall::right ? tank_width_ - x.x() : x.y());
      g.overlap = r_i - distance;
      g.lever_i = x + r_i * g.n - body_i.centre;
      g.contact_velocity = soil.velocity[i] + soil.angular_velocity[i] * r_i * g.t;
      g.relative_spin = soil.angular_velocity[i];
      g.rolling_radius = r_i;
      resolve(g, params_.soil_wall, zeta_wall_, body_i.mass, is_new, dt, c,
              contact_load[soil.body[i]], nullptr);
    }
    stats.new_contacts += is_new;
    stats.max_overlap = std::max(stats.max_overlap, g.overlap);
    const double relative = g.overlap / smaller_diameter;
    if (relative > stats.max_relative_overlap) {
      stats.max_relative_overlap = relative;
      stats.worst_member = i;
      stats.worst_partner = c.partner;
    }
  }
  contacts_ = std::move(found);
  stats.contacts = contacts_.size();
  return stats;
}

} // namespace mpslab

namespace mpslab {

void SpringDashpotContacts::save(StateWriter& out) const {
  out.put(contacts_);
  out.put(neighbour_pairs_);
  out.put(reference_position_);
  out.put(skin_);
}

void SpringDashpotContacts::load(StateReader& in) {
  in.get(contacts_);
  in.get(neighbour_pairs_);
  in.get(reference_position_);
  in.get(skin_);
}

} // namespace mpslab
