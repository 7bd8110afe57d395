// Linear spring-dashpot contacts with Coulomb friction: contact search, geometry and history
// (formulas in dem_contacts.hpp; the force law in dem_contact_law.cpp).
#include "methods/dem_contacts.hpp"

#include "methods/restitution.hpp"
#include "operators/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace mpslab::dem {

template <int D>
SpringDashpotContacts<D>::SpringDashpotContacts(const DemParameters& params, double tank_width,
                                                double depth)
    : params_(params), tank_width_(tank_width), depth_(depth),
      zeta_soil_(damping_ratio_for_restitution(params.soil_soil.restitution)),
      zeta_wall_(damping_ratio_for_restitution(params.soil_wall.restitution)) {}

template <int D>
void SpringDashpotContacts<D>::rebuild_neighbour_pairs(const SoilMembers<D>& soil) {
  double smallest = std::numeric_limits<double>::infinity();
  for (double L : soil.diameter)
    smallest = std::min(smallest, L);
  skin_ = params_.neighbour_skin * smallest;
  const double skin = skin_;
  const auto reach = [skin](double a, double b) { return 0.5 * (a + b) + skin; };
  CellGridSearch<D, decltype(reach)> search(soil.position, soil.diameter, reach);
  neighbour_pairs_.clear();
  for (std::size_t i = 0; i < soil.size(); ++i) {
    const std::size_t first = neighbour_pairs_.size();
    search.for_each_neighbour(i, [&](std::size_t j, const Vec<D>&, double) {
      if (j > i && soil.body[j] != soil.body[i])
        neighbour_pairs_.emplace_back(i, j);
    });
    std::sort(neighbour_pairs_.begin() + static_cast<long>(first), neighbour_pairs_.end());
  }
  reference_position_ = soil.position;
}

template <int D>
std::vector<DemContact<D>> SpringDashpotContacts<D>::candidates(const SoilMembers<D>& soil) {
  // Verlet list: valid while no member has moved by more than half the skin since it was built.
  bool rebuild = reference_position_.size() != soil.size();
  for (std::size_t i = 0; i < soil.size() && !rebuild; ++i)
    rebuild = (soil.position[i] - reference_position_[i]).squaredNorm() > 0.25 * skin_ * skin_;
  if (rebuild)
    rebuild_neighbour_pairs(soil);
  std::vector<DemContact<D>> found;
  std::size_t pair = 0;
  for (std::size_t i = 0; i < soil.size(); ++i) {
    const double r = 0.5 * soil.diameter[i];
    const Vec<D>& x = soil.position[i];
    // Partner codes in increasing order: back (-5), front (-4), floor (-3), right (-2), left (-1),
    // then members j > i.
    if constexpr (D == 3) {
      if (depth_ - x.z() < r)
        found.push_back({i, static_cast<long>(TankWall::back)});
      if (x.z() < r)
        found.push_back({i, static_cast<long>(TankWall::front)});
    }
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

template <int D>
void SpringDashpotContacts<D>::wall_geometry(const SoilMembers<D>& soil, const RigidBody<D>& body,
                                             std::size_t i, TankWall wall, PairGeometry& g) const {
  const Vec<D>& x = soil.position[i];
  const double r_i = 0.5 * soil.diameter[i];
  double distance = 0.0;
  g.n.setZero();
  switch (wall) {
  case TankWall::left:
    g.n.x() = -1.0;
    distance = x.x() - left_wall_;
    break;
  case TankWall::right:
    g.n.x() = 1.0;
    distance = tank_width_ - x.x();
    break;
  case TankWall::floor:
    g.n.y() = -1.0;
    distance = x.y();
    break;
  case TankWall::front:
    g.n[D - 1] = -1.0;
    distance = x[D - 1];
    break;
  case TankWall::back:
    g.n[D - 1] = 1.0;
    distance = depth_ - x[D - 1];
    break;
  }
  g.overlap = r_i - distance;
  g.lever_i = x + r_i * g.n - body.centre;
  if constexpr (D == 2) {
    g.t = Vec<2>(-g.n.y(), g.n.x());
    g.contact_velocity = soil.velocity[i] + soil.angular_velocity[i] * r_i * g.t;
  } else {
    g.contact_velocity = soil.velocity[i] + (r_i * soil.angular_velocity[i]).cross(g.n);
  }
  g.relative_spin = soil.angular_velocity[i];
  g.rolling_radius = r_i;
}

template <int D>
ContactStatistics
SpringDashpotContacts<D>::evaluate(const SoilMembers<D>& soil, std::span<const RigidBody<D>> bodies,
                                   double dt, std::vector<BodyLoad<D>>& contact_load) {
  contact_load.assign(bodies.size(), BodyLoad<D>{});
  std::vector<DemContact<D>> found = candidates(soil);
  ContactStatistics stats;
  std::size_t previous = 0;
  for (DemContact<D>& c : found) {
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
    const RigidBody<D>& body_i = bodies[soil.body[i]];
    const double r_i = 0.5 * soil.diameter[i];
    PairGeometry g;
    double smaller_diameter = soil.diameter[i];
    if (c.partner >= 0) {
      const std::size_t j = static_cast<std::size_t>(c.partner);
      const RigidBody<D>& body_j = bodies[soil.body[j]];
      const double r_j = 0.5 * soil.diameter[j];
      const Vec<D> d = soil.position[j] - soil.position[i];
      const double dist = d.norm();
      g.n = d / dist;
      g.overlap = r_i + r_j - dist;
      g.lever_i = soil.position[i] + r_i * g.n - body_i.centre;
      g.lever_j = soil.position[j] - r_j * g.n - body_j.centre;
      if constexpr (D == 2) {
        g.t = Vec<2>(-g.n.y(), g.n.x());
        g.contact_velocity =
            soil.velocity[i] - soil.velocity[j] +
            (soil.angular_velocity[i] * r_i + soil.angular_velocity[j] * r_j) * g.t;
      } else {
        g.contact_velocity =
            soil.velocity[i] - soil.velocity[j] +
            (r_i * soil.angular_velocity[i] + r_j * soil.angular_velocity[j]).cross(g.n);
      }
      g.relative_spin = soil.angular_velocity[i] - soil.angular_velocity[j];
      g.rolling_radius = r_i * r_j / (r_i + r_j);
      smaller_diameter = std::min(smaller_diameter, soil.diameter[j]);
      const double m_star = body_i.mass * body_j.mass / (body_i.mass + body_j.mass);
      resolve(g, params_.soil_soil, zeta_soil_, m_star, is_new, dt, c, contact_load[soil.body[i]],
              &contact_load[soil.body[j]]);
    } else {
      wall_geometry(soil, body_i, i, static_cast<TankWall>(c.partner), g);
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

template <int D>
void SpringDashpotContacts<D>::save(StateWriter& out) const {
  if constexpr (D == 2) {
    out.put(contacts_);
  } else {
    out.put(contacts_.size());
    for (const DemContact<D>& c : contacts_)
      out.io(c.i, c.partner, c.tangential_displacement, c.rolling_angle, c.overlap, c.normal_force);
  }
  out.put(neighbour_pairs_);
  out.put(reference_position_);
  out.put(skin_);
}

template <int D>
void SpringDashpotContacts<D>::load(StateReader& in) {
  if constexpr (D == 2) {
    in.get(contacts_);
  } else {
    std::size_t n = 0;
    in.get(n);
    if (n > in.remaining())
      throw std::runtime_error("checkpoint is corrupt (a list of " + std::to_string(n) +
                               " contacts)");
    contacts_.resize(n);
    for (DemContact<D>& c : contacts_)
      in.io(c.i, c.partner, c.tangential_displacement, c.rolling_angle, c.overlap, c.normal_force);
  }
  in.get(neighbour_pairs_);
  in.get(reference_position_);
  in.get(skin_);
}

template class SpringDashpotContacts<2>;
template class SpringDashpotContacts<3>;

} // namespace mpslab::dem
