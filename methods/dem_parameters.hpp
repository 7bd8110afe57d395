// DEM parameters (docs/method.md section 4): linear spring-dashpot with Coulomb friction, Cundall &
// Strack (1979), Geotechnique 29:47. Forces are per metre of depth in 2D, so stiffnesses are in N/m
// per metre depth (= Pa); in 3D forces are in N and stiffnesses in N/m.
//
//   F_n = max(0, k_n delta + c_n d(delta)/dt),  c_n = 2 zeta sqrt(m* k_n),  m* = m_i m_j / (m_i +
//   m_j) F_t = -k_t xi - c_t v_t, |F_t| <= mu F_n,   c_t = 2 zeta sqrt(m* k_t) zeta such that the
//   restitution of the clipped (no-tension) model is e (Schwager & Poeschel 2007). dt_dem <=
//   dt_fraction * t_c,  t_c = pi sqrt(m*_min / k_n) of the stiffest possible contact.
//
// Defaults are docs/method.md's choices (Toyota & Kobayashi give none); the run config sets them in
// the
// `[dem]` table.
#pragma once

#include <optional>

namespace mpslab {

// One contact law; the soil-soil and soil-wall pairs each have their own.
struct ContactLaw {
  // k_n [N/m per m depth]. At v = 2.4 m/s (the seed case's dam-break front, sqrt(2 g 0.3 m)) a
  // 2.5 cm grain on a wall overlaps v sqrt(m / k_n) = 1.2 % of its diameter, while a 19-member
  // group puts its apparent mass (contact_masses, rigid_groups.hpp) behind one 0.5 cm member: 3.3 %
  // of the member's diameter (10 % at k_n = 1e7; tests/methods/test_dem_group_contacts.cpp).
  double normal_stiffness = 1e8;
  std::optional<double> tangential_stiffness; // k_t [N/m per m depth]; unset: k_n / 4
  double restitution = 0.5; // e in (0, 1]: actual normal restitution of one impact
  double friction = 0.5;    // mu >= 0: Coulomb coefficient, |F_t| <= mu F_n
  // Rolling resistance coefficient mu_r >= 0 (dimensionless, 0 = off): a torque of magnitude at
  // most mu_r R* F_n, R* = R_i R_j / (R_i + R_j) (R_i for a wall), against the relative rolling of
  // the pair.
  double rolling_friction = 0.0;

  double k_t() const { return tangential_stiffness.value_or(0.25 * normal_stiffness); }
};

struct DemParameters {
  ContactLaw soil_soil;
  ContactLaw soil_wall;
  // dt_dem = dt_fraction * t_c of the stiffest contact (docs/method.md: at most 1/20). Larger than
  // max_dt_fraction is refused before the run: the contact would not be resolved.
  double dt_fraction = 1.0 / 20.0;
  static constexpr double max_dt_fraction = 1.0 / 10.0;
  // Fault detection: an overlap beyond this fraction of the smaller diameter of the pair stops the
  // run. A 2.5 cm grain at 1 m/s on a wall overlaps 1.2 %; a 19-member group (its whole mass behind
  // one 0.5 cm member) about 6 %, and 12 % at 2 m/s.
  double max_overlap_fraction = 0.2;
  // Overlap (fraction of the smaller diameter) still accepted at start, for piles built exactly
  // touching.
  double initial_overlap_tolerance = 1e-6;
  // Integrate the damping impulse of a new contact from its onset time (estimated as delta / (d
  // delta/dt)), instead of from the step boundary; removes the O(dt) phase error of the
  // damping-force jump at first touch (at dt = t_c/50, e = 0.2: worst-case restitution error 4.5 %
  // without, 0.4 % with). A choice.
  bool onset_damping_correction = true;
  // Skin of the contact candidate list, as a fraction of the smallest soil diameter. Performance
  // only: the contacts found do not depend on it.
  double neighbour_skin = 0.2;
};

} // namespace mpslab
