// Linear spring-dashpot contacts with Coulomb friction and tangential history, Cundall & Strack
// (1979), Geotechnique 29:47 (docs/method.md section 4), between soil members of different bodies
// and with the tank's walls (planes x = 0, x = W, y = 0 at the inner faces, open top, infinite
// mass). Per contact, with n the unit normal from member i towards its partner j and t = (-n_y,
// n_x):
//   delta = (L_i + L_j)/2 - |x_j - x_i|  (wall: L_i/2 - distance to the plane),  contact while
//   delta > 0 v_c   = v_i - v_j + (omega_i L_i/2 + omega_j L_j/2) t      (contact-point velocity of
//   i relative to j) F_n   = max(0, k_n delta + c_n v_c.n),        xi += (v_c.t) dt, f_t   = -k_t
//   xi - c_t v_c.t, if |f_t| > mu F_n: f_t = mu F_n sign(f_t), xi = -f_t / k_t (slip) force on i: F
//   = -F_n n + f_t t, on j: -F; torque on the body of i about its centre X_i: (x_i + (L_i/2) n -
//   X_i) x F, on the body of j: (x_j - (L_j/2) n - X_j) x (-F). c = 2 zeta sqrt(m* k) with m* from
//   the *bodies'* masses; zeta from the clipped restitution (restitution.hpp).
// Optional rolling resistance (mu_r > 0): a rolling spring with history theta_r += (omega_i -
// omega_j) dt, M_r = -k_r theta_r, k_r = k_t R*^2 (Iwashita & Oda 1998), capped at mu_r R* F_n
// (slip resets theta_r); torque M_r on the body of i, -M_r on the body of j. Members of one body
// never contact each other. Contacts are kept sorted by (i, partner), so sums are deterministic.
// Candidate pairs come from a Verlet list (cell grid with a skin, rebuilt once a member has moved
// by half the skin): the contacts found are exactly those of a fresh search.
#pragma once

#include "methods/dem_parameters.hpp"
#include "methods/dem_soil_members.hpp"
#include "methods/rigid_groups.hpp"
#include "methods/state_archive.hpp"

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace mpslab {

// Partner codes of a wall contact (a member partner is its local index >= 0).
enum class TankWall : long { left = -1, right = -2, floor = -3 };

struct DemContact {
  std::size_t i = 0;
  long partner = 0;                     // member j > i, or a TankWall code
  double tangential_displacement = 0.0; // xi along t
  double rolling_angle = 0.0;           // theta_r
  double overlap = 0.0;                 // delta at the last evaluation
  double normal_force = 0.0;            // F_n at the last evaluation
};

struct ContactStatistics {
  std::size_t contacts = 0;          // active contacts after this evaluation
  std::size_t new_contacts = 0;      // contacts that were not active at the previous evaluation
  double max_overlap = 0.0;          // largest delta [m]
  double max_relative_overlap = 0.0; // largest delta / min(L_i, L_j)
  std::size_t worst_member = 0;      // member and partner of the largest relative overlap
  long worst_partner = 0;
};

class SpringDashpotContacts {
public:
  SpringDashpotContacts(const DemParameters& params, double tank_width);

  // Finds the contacts of the members' current state, updates their history and sets contact_load
  // (one per body, zeroed first). dt is the step the forces act over (history increment, onset
  // window); dt = 0 evaluates without advancing any history (the initial state).
  ContactStatistics evaluate(const SoilMembers& soil, std::span<const RigidBody> bodies, double dt,
                             std::vector<BodyLoad>& contact_load);

  const std::vector<DemContact>& contacts() const { return contacts_; }
  // The left wall's plane, x = 0 by default; a dam's gate during the dry settling
  // (SoilIntegrator::settle).
  void set_left_wall(double x) { left_wall_ = x; }
  // Contact history and the Verlet list, for checkpoints (state_archive.hpp).
  void save(StateWriter& out) const;
  void load(StateReader& in);
  double soil_soil_damping_ratio() const { return zeta_soil_; }
  double soil_wall_damping_ratio() const { return zeta_wall_; }

private:
  struct PairGeometry;
  void resolve(const PairGeometry& g, const ContactLaw& law, double zeta, double reduced_mass,
               bool is_new, double dt, DemContact& contact, BodyLoad& load_i,
               BodyLoad* load_j) const;
  std::vector<DemContact> candidates(const SoilMembers& soil);
  void rebuild_neighbour_pairs(const SoilMembers& soil);

  DemParameters params_;
  double tank_width_;
  double left_wall_ = 0.0;
  double zeta_soil_;
  double zeta_wall_;
  std::vector<DemContact> contacts_;
  // Verlet list of member pairs (i < j, different bodies) closer than (L_i + L_j)/2 + skin, sorted.
  std::vector<std::pair<std::size_t, std::size_t>> neighbour_pairs_;
  std::vector<Vec<2>> reference_position_;
  double skin_ = 0.0;
};

} // namespace mpslab
