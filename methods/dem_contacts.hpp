// Linear spring-dashpot contacts with Coulomb friction and tangential history, Cundall & Strack
// (1979), Geotechnique 29:47 (docs/method.md section 4), between soil members of different bodies
// and with the tank's walls (planes x = 0, x = W, y = 0 at the inner faces, open top, infinite
// mass; in 3-D also z = 0 and z = depth). Per contact, with n the unit normal from member i
// towards its partner j:
//   delta = (L_i + L_j)/2 - |x_j - x_i|  (wall: L_i/2 - distance to the plane), contact while
//   delta > 0;
//   v_c = v_i - v_j + (L_i/2 omega_i + L_j/2 omega_j) x n  (contact-point velocity of i relative
//   to j; in 2-D omega x n = omega t with t = (-n_y, n_x));
//   F_n = max(0, k_n delta + c_n v_c.n).
// Tangential spring, 2-D (a scalar along t): xi += (v_c.t) dt, f_t = -k_t xi - c_t v_c.t, if
// |f_t| > mu F_n: f_t = mu F_n sign(f_t), xi = -f_t / k_t (slip).
// Tangential spring, 3-D (a vector in the tangent plane): first the stored xi is turned into the
// current tangent plane keeping its length, xi <- |xi| (xi - (xi.n) n) / |xi - (xi.n) n| (Luding
// 2008, Granular Matter 10:235, eq. 17; the rotate-and-rescale of LAMMPS pair granular, tangential
// linear_history), then with v_t = v_c - (v_c.n) n: xi += v_t dt, f_t = -k_t xi - c_t v_t, if
// |f_t| > mu F_n: f_t = mu F_n f_t / |f_t|, xi = -f_t / k_t (slip).
// Force on i: F = -F_n n + f_t (2-D: f_t t), on j: -F; torque on the body of i about its centre
// X_i: (x_i + (L_i/2) n - X_i) x F, on the body of j: (x_j - (L_j/2) n - X_j) x (-F).
// c = 2 zeta sqrt(m* k) with m* from the *bodies'* masses; zeta from the clipped restitution
// (restitution.hpp).
// Optional rolling resistance (mu_r > 0; Iwashita & Oda 1998, J. Eng. Mech. 124:285): a rolling
// spring with history theta_r, M_r = -k_r theta_r, k_r = k_t R*^2, capped at mu_r R* F_n (slip sets
// theta_r = -M_r / k_r); torque M_r on the body of i, -M_r on the body of j. 2-D: theta_r +=
// (omega_i - omega_j) dt. 3-D: theta_r is a vector in the tangent plane, turned into the current
// plane keeping its length as xi, and theta_r += w_r dt with w_r the rolling part of omega_i -
// omega_j (its component in the tangent plane; the twist about n is not resisted).
// Members of one body never contact each other. Contacts are kept sorted by (i, partner), so sums
// are deterministic. Candidate pairs come from a Verlet list (cell grid with a skin, rebuilt once a
// member has moved by half the skin): the contacts found are exactly those of a fresh search.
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

// Partner codes of a wall contact (a member partner is its local index >= 0); front (z = 0) and
// back (z = depth) only in 3-D.
enum class TankWall : long { left = -1, right = -2, floor = -3, front = -4, back = -5 };

struct ContactStatistics {
  std::size_t contacts = 0;          // active contacts after this evaluation
  std::size_t new_contacts = 0;      // contacts that were not active at the previous evaluation
  double max_overlap = 0.0;          // largest delta [m]
  double max_relative_overlap = 0.0; // largest delta / min(L_i, L_j)
  std::size_t worst_member = 0;      // member and partner of the largest relative overlap
  long worst_partner = 0;
};

namespace dem {

// The history vectors have the types of Angular<D>: a scalar in 2-D (xi along t, theta_r about z),
// a 3-vector in 3-D.
template <int D>
struct DemContact {
  std::size_t i = 0;
  long partner = 0;                                       // member j > i, or a TankWall code
  Angular<D> tangential_displacement = zero_angular<D>(); // xi (along t in 2-D)
  Angular<D> rolling_angle = zero_angular<D>();           // theta_r
  double overlap = 0.0;                                   // delta at the last evaluation
  double normal_force = 0.0;                              // F_n at the last evaluation
};

template <int D>
class SpringDashpotContacts {
public:
  // depth: the tank's extent in z (walls z = 0 and z = depth), used in 3-D only.
  SpringDashpotContacts(const DemParameters& params, double tank_width, double depth = 0.0);

  // Finds the contacts of the members' current state, updates their history and sets contact_load
  // (one per body, zeroed first). dt is the step the forces act over (history increment, onset
  // window); dt = 0 evaluates without advancing any history (the initial state).
  ContactStatistics evaluate(const SoilMembers<D>& soil, std::span<const RigidBody<D>> bodies,
                             double dt, std::vector<BodyLoad<D>>& contact_load);

  const std::vector<DemContact<D>>& contacts() const { return contacts_; }
  // The left wall's plane, x = 0 by default; a dam's gate during the dry settling
  // (SoilIntegrator::settle).
  void set_left_wall(double x) { left_wall_ = x; }
  // Contact history and the Verlet list, for checkpoints (state_archive.hpp).
  void save(StateWriter& out) const;
  void load(StateReader& in);
  double soil_soil_damping_ratio() const { return zeta_soil_; }
  double soil_wall_damping_ratio() const { return zeta_wall_; }

  // The geometry of one contact (dem_contact_law.cpp resolves it).
  struct PairGeometry {
    Vec<D> n = Vec<D>::Zero(), t = Vec<D>::Zero(); // t: 2-D only
    double overlap = 0.0;
    Vec<D> lever_i = Vec<D>::Zero(), lever_j = Vec<D>::Zero(); // contact point minus body centre
    Vec<D> contact_velocity = Vec<D>::Zero();                  // v_c of i relative to j
    Angular<D> relative_spin = zero_angular<D>();              // omega_i - omega_j
    double rolling_radius = 0.0;                               // R*
  };

private:
  void resolve(const PairGeometry& g, const ContactLaw& law, double zeta, double reduced_mass,
               bool is_new, double dt, DemContact<D>& contact, BodyLoad<D>& load_i,
               BodyLoad<D>* load_j) const;
  void wall_geometry(const SoilMembers<D>& soil, const RigidBody<D>& body, std::size_t i,
                     TankWall wall, PairGeometry& g) const;
  std::vector<DemContact<D>> candidates(const SoilMembers<D>& soil);
  void rebuild_neighbour_pairs(const SoilMembers<D>& soil);

  DemParameters params_;
  double tank_width_;
  double depth_;
  double left_wall_ = 0.0;
  double zeta_soil_;
  double zeta_wall_;
  std::vector<DemContact<D>> contacts_;
  // Verlet list of member pairs (i < j, different bodies) closer than (L_i + L_j)/2 + skin, sorted.
  std::vector<std::pair<std::size_t, std::size_t>> neighbour_pairs_;
  std::vector<Vec<D>> reference_position_;
  double skin_ = 0.0;
};

} // namespace dem

using DemContact = dem::DemContact<2>;
using SpringDashpotContacts = dem::SpringDashpotContacts<2>;

} // namespace mpslab
