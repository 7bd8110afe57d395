// One semi-implicit MPS step (Koshizuka & Oka 1996; docs/method.md section 3), written once for
// every combination of the operator policies (operators/policies.hpp), the step's own policies
// (step_policies.hpp) and any linear solver.
//
//   0. particle shifting (policy, off by default) at r^n
//   1. neighbour list at r^n (with a skin: searched again only when a particle moved more than
//   half the skin since the last search, otherwise refreshed; shared by every operator)
//   2. explicit: u* = u + dt (nu_ij-weighted lap u + g) for fluid (and for soil under the
//   `mixture` soil-pressure policy; soil_pressure.hpp); r* = r + dt u* for fluid only
//   3. collision (policy), free-surface test on r*, PPE assembly with the constraint as source,
//   solve
//   4. correction u = u* - (dt / rho_i) grad p, r = r* + dt (u - u*) for fluid
//   5. soil: the hydrodynamic acceleration a_h = (u - u^n) / dt (+ g + nu lap u under
//   `pore_pressure`) is kept for the soil integrator, which alone moves
//      soil particles (soil velocities and positions are restored here).
// Each phase visits its own policy variant once; no template spans all axes (docs/architecture.md
// "Policies").
#pragma once

#include "linear_solvers/linear_solver.hpp"
#include "methods/ppe_system.hpp"
#include "methods/state_archive.hpp"
#include "methods/step_policy_concepts.hpp"
#include "methods/tank_bounds.hpp"
#include "operators/policies.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpslab {

struct MpsSettings {
  OperatorPolicies operators;
  ConstraintPolicy constraint = DensityConstraint{};
  CollisionPolicy collision = TextbookCollision{};
  PpeDensityPolicy ppe_density = PairAverageDensity{};
  NegativePressurePolicy negative_pressure = ClampNegativePressure{};
  SurfacePressurePolicy surface_pressure = ParticleSurfacePressure{};
  EscapePolicy escape = RemoveEscaped{};
  WallPenetrationPolicy wall_penetration = WallPenetrationFault{};
  SoilPressurePolicy soil_pressure = PorePressureSoil{};
  SoilBoundaryPolicy soil_boundary = DirichletSoilBoundary{};
  ShiftingPolicy shifting = NoShifting{};
  LinearSolverSettings solver;
  bool warm_start = true;
  bool stop_on_solver_failure = true;
  double fluid_viscosity = 1e-6; // nu_l
  double soil_viscosity = 1e-6;  // nu_mix, any pair with a soil particle
  double gravity = 9.81;
  TankBounds tank;
  // The neighbour list's skin, in l0: pairs are searched to re + skin and the list is kept until a
  // particle has moved skin / 2. Any skin gives the same numbers (update_neighbours); a larger one
  // searches less often and refreshes more pairs each step.
  double neighbour_skin = 0.4;
};

// A combination of policies and solver that cannot work: the config key at fault and why. Checked
// when the config is read and again by MpsStep:
//   - soil_boundary = 'solid_face' with a gradient that is not linear in p_j - p^_i (it mirrors the
//     face's pressure; the CMPS gradient also reads p^_j, the corrected ones C_i);
//   - solid_face with a symmetric or symmetrisable solver (the face is left out of its fluid rows
//     only, which no row scaling repairs);
//   - a solver that needs a symmetric matrix (CG, incomplete Cholesky, CHOLMOD) with a policy set
//     whose PPE matrix is general (any weight scaling, the per-row density, a Laplacian other than
//     the classic one).
struct PolicyConflict {
  std::string key;     // e.g. "solver.name"; empty: no conflict
  std::string message; // what is wrong and what to choose instead
};
PolicyConflict policy_conflict(const MpsSettings& settings);

// A fault inside a step: the message names the step, time, particle and quantity.
class StepFault : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct StepReport {
  SolveResult solve;
  std::size_t unknowns = 0;
  std::size_t surface = 0;
  std::size_t collisions = 0;
  std::size_t escaped = 0;
  std::size_t wall_reflections = 0; // fluid particles put back by wall_penetration = reflect
  std::size_t neighbour_pairs = 0;  // stored (i, j) pairs of the list after the last update
  bool neighbour_rebuilt = false;   // the neighbour list was searched again in this step
};

// Wall time of each phase of the step, in s, summed over the steps. surface is the free-surface
// test (its number density and, for the area tests, the lattice sums), before the shifting and
// before the PPE; shifting is the shift itself.
struct PhaseTimes {
  double neighbours = 0, surface = 0, shifting = 0, explicit_step = 0, collision = 0, assembly = 0,
         solve = 0, correction = 0;
};

// The step in D = 2 or 3 dimensions (y is vertical; gravity along -y). Instantiated for both.
template <int D>
class MpsStep {
public:
  MpsStep(const MpsSettings& settings, const ParticleCloud<D>& cloud);

  // Advances fluid by dt; soil velocities and positions are left as they were (see
  // hydrodynamic_acceleration).
  StepReport advance(ParticleCloud<D>& cloud, double dt, long step_index, double time);

  const std::vector<Vec<D>>& hydrodynamic_acceleration() const { return a_hydro_; }
  const std::vector<double>& number_density() const { return n_; }
  const std::vector<char>& surface() const { return surface_; }
  const ReferenceValues& reference() const { return ref_; }
  const NeighbourList<D>& neighbours() const { return list_; }
  const PpeSystem& last_system() const { return system_; }
  const PhaseTimes& times() const { return times_; }
  const MpsSettings& settings() const { return settings_; }
  MatrixSymmetry symmetry() const { return symmetry_; }
  std::string solver_description() const { return solver_->describe(); }

  // The state that outlives a step (the reference values), for checkpoints.
  void save(StateWriter& out) const;
  void load(StateReader& in);

  // Frees the work memory of a step (neighbour list, PPE system, scratch fields) before the final
  // report, which reads only the number density, the surface flags and the reference values; the
  // next advance() would search and assemble again.
  void release_work_memory();

  // Reference values follow the particles: call after particles were removed (escaped).
  void remove_particles(const std::vector<char>& removed);

private:
  // n_ and surface_ at the current positions (number density, then the free-surface policy).
  void detect_surface(const ParticleCloud<D>& cloud);
  // Particle shifting at r^n (particle_shifting.hpp); refreshes the list after a shift.
  void shifting_phase(ParticleCloud<D>& cloud, StepReport& report);
  void explicit_phase(ParticleCloud<D>& cloud, double dt);
  void pressure_phase(ParticleCloud<D>& cloud, double dt, StepReport& report, long step,
                      double time);
  void correction_phase(ParticleCloud<D>& cloud, double dt);
  // Refreshes the neighbour list at the current positions, or searches again when a particle moved
  // more than half the skin since the last search; returns true after a search.
  bool update_neighbours(const ParticleCloud<D>& cloud);
  std::size_t remove_escaped(ParticleCloud<D>& cloud, long step, double time,
                             std::size_t& reflected);
  void check_finite(const ParticleCloud<D>& cloud, long step, double time) const;

  MpsSettings settings_;
  MatrixSymmetry symmetry_;
  bool pore_pressure_;        // soil_pressure is pore_pressure or pore_head (soil_pressure.hpp)
  bool head_form_;            // soil_pressure is pore_head
  double pore_water_density_; // rho_w: the fluid particles' density (pore_head)
  bool solid_face_; // settings_.soil_boundary is SolidFaceSoilBoundary (soil_boundary.hpp)
  std::unique_ptr<LinearSolver> solver_;
  ReferenceValues ref_;
  NeighbourList<D> list_;
  std::vector<Vec<D>> list_origin_; // positions at the last search
  PpeSystem system_;
  std::vector<double> n_, n_start_, div_, lap_coefficient_, ppe_density_;
  std::vector<char> surface_, own_reference_, face_, wet_; // face_: solid_face soil
  std::vector<Vec<D>> u_start_, r_start_, lap_u_, grad_p_, a_hydro_, a_explicit_;
  PhaseTimes times_;
};

} // namespace mpslab
