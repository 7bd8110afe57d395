// The one thing that moves soil (docs/method.md sections 3.5, 4, 5): DEM contacts and rigid groups,
// sub-cycled inside an MPS step with the MPS step's hydrodynamic acceleration held constant over
// the sub-steps; in 2-D (discs, per unit depth) and 3-D (spheres; a tank with side walls z = 0 and
// z = depth).
//
// Every soil particle belongs to a rigid body: a free grain (group = -1) is a body of one member, a
// rigid group (same group id >= 0) a body of its members. Each sub-step of length h <= dt_dem =
// dt_fraction t_c is velocity Verlet on the bodies, with the velocity-dependent contact forces
// evaluated at the predicted velocity:
//   V += (F^n/M) h/2, omega += (T^n/I) h/2;  X += V h, theta += omega h;  members placed from the
//   body frame; contacts at (X^{n+1}, V + (F^n/M) h/2)  ->  F^{n+1}, T^{n+1};  V += (F^{n+1}/M)
//   h/2, omega += (T^{n+1}/I) h/2,
// F = F_contact + sum m_k a_h,k, T likewise (rigid_groups.hpp). In 3-D the kicks act on the
// angular momentum, L += T h/2, and the drift is the free rotation of rigid_groups.hpp. For a
// constant force this is exact (a free group in gravity falls exactly like a point mass); with e =
// 1, mu = 0 it is symplectic. t_c = pi sqrt(m*/k_n) of the stiffest possible contact, m* from the
// bodies' masses.
#pragma once

#include <csignal>

#include "methods/dem_contacts.hpp"
#include "methods/dem_parameters.hpp"
#include "methods/dem_soil_members.hpp"
#include "methods/rigid_groups.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/vec.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace mpslab {

// One row of the run's soil.csv: per body (free grain or rigid group), per unit depth.
struct SoilBodyRecord {
  std::size_t id = 0; // body index: bodies ordered by their first member in the cloud
  int group = -1;     // rigid-group id, -1 for a free grain
  double x = 0.0, y = 0.0, angle = 0.0; // centre of mass [m], rotation since the start [rad]
  double u = 0.0, v = 0.0, omega = 0.0; // velocity [m/s], angular velocity [rad/s]
  Vec<2> hydrodynamic_force =
      Vec<2>::Zero();               // sum m_k a_h,k of the last advance [N/m] (includes gravity)
  double hydrodynamic_torque = 0.0; // about the centre of mass [N m/m]
  Vec<2> contact_force = Vec<2>::Zero(); // mean over the sub-steps of the last advance [N/m]
  double contact_torque = 0.0;           // mean over the sub-steps of the last advance [N m/m]
};

namespace dem {

template <int D>
class SoilIntegrator {
public:
  // Takes the soil particles of the cloud, groups them into bodies and validates the start
  // (dem_validation.hpp; std::invalid_argument on bad input). tank_width W: the walls are x = 0, x
  // = W, y = 0, and in 3-D z = 0, z = depth (depth > 0; ignored in 2-D).
  SoilIntegrator(const ParticleCloud<D>& cloud, const DemParameters& params, double tank_width,
                 double depth = 0.0);

  // Advances the soil by dt_mps in equal sub-steps <= dt_dem. hydrodynamic_acceleration: one per
  // cloud particle (gravity included; ignored for non-soil). Writes soil positions, velocities and
  // angular velocities to the cloud. Soil particles may not be removed from the cloud between calls
  // (others may). Throws std::runtime_error on an overlap beyond max_overlap_fraction or a
  // non-finite state.
  void advance(ParticleCloud<D>& cloud, std::span<const Vec<D>> hydrodynamic_acceleration,
               double dt_mps);
  // Held fixed: advance() records the hydrodynamic load of every body but moves nothing (bodies
  // and members keep their place at zero velocity); the water still sees them. For force
  // measurements (buoyancy, drag on a held body).
  void hold_fixed(bool fixed);
  bool fixed() const { return fixed_; }
  // Dry DEM-only settling: advance with hydrodynamic acceleration = gravity for `duration`.
  // With gate > 0 the left wall stands at x = gate meanwhile, as the gate that holds a dam
  // break's water column, so that no body rolls into the water it is released beside.
  // With `stop`: checked before every sub-step; returns false (the settling cut short) once it is
  // set, true when the settling ran its full duration.
  bool settle(ParticleCloud<D>& cloud, const Vec<D>& gravity, double duration,
              const volatile std::sig_atomic_t* stop = nullptr, double gate = 0.0);

  double contact_duration() const { return contact_duration_; } // t_c of the stiffest contact [s]
  double dt_dem() const { return dt_dem_; }                     // dt_fraction * t_c [s]
  double last_substep() const { return last_substep_; }         // h of the last advance [s]
  double time() const { return time_; }              // DEM time, advanced by every sub-step
  void set_time(double t) { time_ = t; }             // e.g. -settle duration before release
  std::size_t substeps() const { return substeps_; } // sub-steps taken so far

  double kinetic_energy() const; // sum (M V^2 + I omega^2) / 2 [J/m in 2-D, J in 3-D]
  double max_overlap() const { return max_overlap_; } // since reset [m]
  double max_relative_overlap() const {
    return max_relative_overlap_;
  } // since reset, / min(L_i, L_j)
  void reset_max_overlap() { max_overlap_ = max_relative_overlap_ = 0.0; }
  std::size_t contact_count() const { return contacts_.contacts().size(); } // active now
  std::size_t contacts_started() const { return contacts_started_; }        // new contacts so far

  const std::vector<RigidBody<D>>& bodies() const { return bodies_; }
  // Sum over the bodies of the hydrodynamic load of the last advance, sum m_k a_h,k (gravity
  // included), force [N/m] and torque about the origin [N m/m].
  BodyLoad<D> total_hydrodynamic_load() const;
  double total_mass() const; // of all bodies [kg/m]
  std::vector<SoilBodyRecord> body_records() const requires(D == 2);
  // The whole integrator state (bodies, members, contact history, loads, counters), for
  // checkpoints.
  void save(StateWriter& out) const;
  void load(StateReader& in);
  template <class Archive, class Integrator>
  static void serialize(Archive& archive, Integrator& integrator);
  const SpringDashpotContacts<D>& contacts() const { return contacts_; }

private:
  void refresh_cloud_index(const ParticleCloud<D>& cloud);
  void substep(double h);
  void check_finite(double t) const;
  void check_overlap(const ContactStatistics& stats) const;
  std::string describe_member(std::size_t k) const;

  DemParameters params_;
  double tank_width_;
  double depth_;
  SoilMembers<D> soil_;
  std::vector<std::size_t> cloud_index_; // local member -> cloud particle
  std::vector<RigidBody<D>> bodies_;
  SpringDashpotContacts<D> contacts_;
  std::vector<BodyLoad<D>> contact_load_, hydrodynamic_load_, mean_contact_load_;
  double contact_duration_ = 0.0, dt_dem_ = 0.0, last_substep_ = 0.0, time_ = 0.0;
  std::size_t substeps_ = 0, contacts_started_ = 0;
  double max_overlap_ = 0.0, max_relative_overlap_ = 0.0;
  bool fixed_ = false;
  const volatile std::sig_atomic_t* stop_ = nullptr; // set during settle(): ends the sub-steps
};

} // namespace dem

using SoilIntegrator = dem::SoilIntegrator<2>;

} // namespace mpslab
