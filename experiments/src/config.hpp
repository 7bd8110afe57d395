// The typed configuration of one run, parsed once from TOML (SI units everywhere).
//
// Every section is a plain struct; its keys are listed once, in config_fields.hpp, and that one
// list drives parsing, validation, `--set` overrides and the `resolved.toml` written into every run
// folder.
#pragma once

#include "methods/dem_parameters.hpp"
#include "methods/step_policies.hpp"
#include "operators/policies.hpp"

#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace mpslab {

// Every policy that declares parameters, one instance each in PoliciesConfig.
using ParameterisedPolicies =
    std::tuple<NumberDensitySurface, AreaSurface, AreaScaledSurface, AreaCoveredSurface,
               NeighbourCountSurface, AlphaShapeSurface, DensityConstraint, MixedConstraint,
               TextbookCollision, FickianShifting, WallReflection>;

// Whether policy P's parameters are held (and so read from a config) in ParameterisedPolicies.
template <class P, class Tuple = ParameterisedPolicies>
constexpr bool configured_policy = false;
template <class P, class... T>
constexpr bool configured_policy<P, std::tuple<T...>> = (std::is_same_v<P, T> || ...);

struct GeometryConfig {
  double tank_width = 0.6;
  double tank_height = 0.4;
  double column_width = 0.2;
  double column_height = 0.3;
  int wall_layers =
      2; // wall particles (pressure unknowns); 2 keeps dummies beyond re_n of the fluid
  double wall_thickness = 0; // wall + dummy thickness in l0; 0 = derived: covers re_lap l0
  double domain_margin =
      0.5; // particles above tank_height + margin (or outside the walls) have escaped, m
};

struct ParticlesConfig {
  double l0 = 0.005;     // fluid particle diameter
  std::string file = ""; // particle CSV instead of the builders (relative to the config file)
};

struct FluidConfig {
  double density = 1000.0;
  double viscosity = 1e-6; // kinematic nu_l
};

struct SoilConfig {
  std::string model = "none"; // none | grains | groups
  std::vector<int> rows = {9, 8, 7, 6};
  double diameter = 0.025;        // grain diameter (a group spans this corner to corner)
  double density = 2650.0;        // grain density, or member density for groups
  double member_diameter = 0.005; // group members
  double centre_x = 0.40;         // pile centre
  double viscosity = 1e-6;        // nu_mix for pairs with a soil particle
  double perturbation = 0.0;      // random grain displacement, in grain diameters (ensembles)
  int seed = 1;
  double settle_time = 0.3; // dry DEM-only settling before the water is released
  double base_y = 0.0;      // height of the pile's lowest point above the floor (0 = resting on it)
  double gap = 0.0;         // clear space between neighbouring grains, in diameters (a porous bed)
  bool fixed = false;       // bodies held in place: the water feels them, they feel the water's
                            // force (recorded) but do not move
};

struct TimeConfig {
  double end = 1.0;
  bool adaptive = true;
  double courant = 0.2;
  double dt_max = 1e-3;
  double dt = 1e-3;          // the fixed step when adaptive = false
  int max_steps = 0;         // 0 = no limit (tests use it for short runs)
  int alternate_threads = 0; // benchmark: blocks of this many steps on 1 and on all threads
};

struct PoliciesConfig {
  std::string radius = "uniform";
  std::string weight = "none";
  std::string gradient = "classic";
  std::string divergence = "classic";
  std::string laplacian = "classic";
  std::string free_surface = "number_density";
  std::string constraint = "density";
  std::string collision = "on";
  std::string ppe_density = "pair_average";
  std::string negative_pressure = "clamp";
  std::string surface_pressure = "particle";
  std::string soil_pressure = "pore_pressure";
  std::string soil_boundary = "dirichlet";
  std::string shifting = "off";
  std::string escape = "remove";
  std::string wall_penetration = "fault";
  double re_n = 2.1;
  double re_lap = 3.1;
  double neighbour_skin = 0.4; // in l0 (MpsSettings::neighbour_skin)
  // The parameters of every policy that has some, each policy's own parameters() keys of the
  // [policies] table (operators/policy_parameter.hpp), at their declared defaults until a config
  // sets them. The chosen policy of each axis is copied from here (step_settings.cpp).
  ParameterisedPolicies parameters;
};

struct SolverConfig {
  std::string name = "eigen_cg_ic";
  // The same choice as a method and a preconditioner (PETSc's KSP and PC types); given with or
  // without name, they must name the same registry entry (resolve_solver_choice).
  std::string method = "cg";
  std::string preconditioner = "ic";
  double tolerance = 1e-8;
  int max_iterations = 10000;
  bool warm_start = true;
  std::string on_failure = "stop"; // stop | warn
  std::vector<std::string> petsc_options = {};
  double dump_time =
      -1.0; // write the PPE system at the first step at or after this time (Matrix Market)
};

// The [dem] table; its defaults are the contact law's and the integrator's (dem_parameters.hpp).
struct DemConfig {
  double kn = ContactLaw{}.normal_stiffness;
  double kt_ratio = 0.25; // k_t / k_n (ContactLaw::k_t when unset)
  double restitution = ContactLaw{}.restitution;
  double friction = ContactLaw{}.friction;
  double wall_kn = ContactLaw{}.normal_stiffness;
  double wall_kt_ratio = 0.25;
  double wall_restitution = ContactLaw{}.restitution;
  double wall_friction = ContactLaw{}.friction;
  double rolling_friction = ContactLaw{}.rolling_friction;
  double dt_fraction = DemParameters{}.dt_fraction;          // dt_dem <= dt_fraction * t_c
  double max_overlap = DemParameters{}.max_overlap_fraction; // fault bound, of the smaller diameter
};

struct OutputConfig {
  double timeseries_interval = 0.01;
  double snapshot_interval = 0.0; // 0 = only the listed times
  std::vector<double> snapshot_times = {0.0};
  bool progress = true;
  std::string front_reference = ""; // CSV "T,Z" (Martin & Moyce form), relative to the config file
  std::string residual_reference = ""; // CSV "tau,H" (Martin & Moyce residual column), likewise
  double hydrostatic_window = 1.0; // time-average the first probe over the last this many seconds
  int checkpoint_steps = 0;        // write checkpoint.bin every this many steps (0 = never)
  double checkpoint_seconds = 0.0; // ... or every this many seconds of wall time (0 = never)
};

struct ProbeConfig {
  std::string name;
  double x = 0.0;
  double y = 0.0;
};

struct RunConfig {
  std::string name;        // the config file's stem
  std::string source_path; // the config file
  GeometryConfig geometry;
  ParticlesConfig particles;
  FluidConfig fluid;
  SoilConfig soil;
  TimeConfig time;
  PoliciesConfig policies;
  SolverConfig solver;
  DemConfig dem;
  OutputConfig output;
  std::vector<ProbeConfig> probes;
  double gravity = 9.81;
};

// A bad config: what() names the file, line, key and what was expected.
class ConfigError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Parses and validates a config file, then applies "section.key=value" overrides (values in TOML
// syntax; a bare word is taken as a string). Throws ConfigError.
RunConfig load_config(const std::string& path, const std::vector<std::string>& overrides = {});
RunConfig parse_config(const std::string& text, const std::string& source_name,
                       const std::vector<std::string>& overrides = {});

// The complete effective config, defaults included, as TOML text (rerunnable).
std::string to_toml(const RunConfig& config);

} // namespace mpslab
