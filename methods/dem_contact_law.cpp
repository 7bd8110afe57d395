// The force law of one contact: normal spring-dashpot, tangential spring with Coulomb slip and the
// optional rolling spring, in 2-D and 3-D (formulas in dem_contacts.hpp).
#include "methods/dem_contacts.hpp"

#include <algorithm>
#include <cmath>

namespace mpslab::dem {

namespace {

// v - (v.n) n, rescaled to the length of v (the history turned into the tangent plane of n); zero
// if v is zero or along n.
Vec<3> turned_into_plane(const Vec<3>& v, const Vec<3>& n) {
  const Vec<3> projected = v - v.dot(n) * n;
  const double length = projected.norm();
  return length > 0.0 ? Vec<3>((v.norm() / length) * projected) : Vec<3>::Zero();
}

// A spring of stiffness k with history s, capped at |k s| <= cap: returns the spring's load f
// (with the extra term `other` added before the cap) and, on slip, sets s = -f / k.
Vec<3> capped_spring(double k, double cap, const Vec<3>& other, Vec<3>& s) {
  Vec<3> f = -k * s + other;
  const double magnitude = f.norm();
  if (magnitude > cap) {
    f *= cap / magnitude;
    s = k > 0.0 ? Vec<3>(-f / k) : Vec<3>::Zero();
  }
  return f;
}

} // namespace

template <int D>
void SpringDashpotContacts<D>::resolve(const PairGeometry& g, const ContactLaw& law, double zeta,
                                       double reduced_mass, bool is_new, double dt,
                                       DemContact<D>& c, BodyLoad<D>& load_i,
                                       BodyLoad<D>* load_j) const {
  const double k_n = law.normal_stiffness, k_t = law.k_t();
  const double c_n = 2.0 * zeta * std::sqrt(reduced_mass * k_n);
  const double c_t = 2.0 * zeta * std::sqrt(reduced_mass * k_t);
  const double approach = g.contact_velocity.dot(g.n);
  // Damping impulse of a new contact from its onset (delta / approach ago) to the end of the kick
  // window.
  double onset = 1.0;
  if (is_new && dt > 0.0 && params_.onset_damping_correction && approach > 0.0)
    onset = (std::min(g.overlap / approach, dt) + 0.5 * dt) / dt;
  const double f_n = std::max(0.0, k_n * g.overlap + c_n * approach * onset);

  Vec<D> force;
  Angular<D> rolling_torque = zero_angular<D>();
  if constexpr (D == 2) {
    const double slide = g.contact_velocity.dot(g.t);
    c.tangential_displacement += slide * dt;
    double f_t = -k_t * c.tangential_displacement - c_t * slide;
    if (std::abs(f_t) > law.friction * f_n) {
      f_t = std::copysign(law.friction * f_n, f_t);
      c.tangential_displacement = k_t > 0.0 ? -f_t / k_t : 0.0;
    }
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
    force = -f_n * g.n + f_t * g.t;
  } else {
    const Vec<3> slide = g.contact_velocity - approach * g.n;
    c.tangential_displacement = turned_into_plane(c.tangential_displacement, g.n) + slide * dt;
    // The slip rule of 2-D: on slip the spring is reset to the capped force, xi = -f_t / k_t.
    const Vec<3> f_t =
        capped_spring(k_t, law.friction * f_n, -c_t * slide, c.tangential_displacement);
    if (law.rolling_friction > 0.0) {
      const double k_r = k_t * g.rolling_radius * g.rolling_radius;
      const double cap = law.rolling_friction * g.rolling_radius * f_n;
      const Vec<3> rolling = g.relative_spin - g.relative_spin.dot(g.n) * g.n;
      c.rolling_angle = turned_into_plane(c.rolling_angle, g.n) + rolling * dt;
      rolling_torque = capped_spring(k_r, cap, Vec<3>::Zero(), c.rolling_angle);
    }
    force = -f_n * g.n + f_t;
  }
  c.overlap = g.overlap;
  c.normal_force = f_n;

  load_i.force += force;
  load_i.torque += cross(g.lever_i, force) + rolling_torque;
  if (load_j) {
    load_j->force -= force;
    load_j->torque += cross(g.lever_j, Vec<D>(-force)) - rolling_torque;
  }
}

template void SpringDashpotContacts<2>::resolve(const PairGeometry&, const ContactLaw&, double,
                                                double, bool, double, DemContact<2>&, BodyLoad<2>&,
                                                BodyLoad<2>*) const;
template void SpringDashpotContacts<3>::resolve(const PairGeometry&, const ContactLaw&, double,
                                                double, bool, double, DemContact<3>&, BodyLoad<3>&,
                                                BodyLoad<3>*) const;

} // namespace mpslab::dem
