// The one list of config keys: for each section, every key with its member and its check. The same
// list reads a TOML table (config.cpp), writes resolved.toml, and names the valid keys in error
// messages.
#pragma once

#include "experiments/src/config.hpp"
#include "experiments/src/policy_names.hpp"
#include "methods/dem_parameters.hpp"

#include <limits>
#include <string>
#include <vector>

namespace mpslab {

// What a value must satisfy; `expected` is the phrase used in error messages.
struct Check {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices = {};
};

inline Check any() {
  return {};
}
inline Check positive(double max = std::numeric_limits<double>::infinity()) {
  return {0.0, max, true};
}
inline Check non_negative(double max = std::numeric_limits<double>::infinity()) {
  return {0.0, max, false};
}
inline Check between(double lo, double hi) {
  return {lo, hi, false};
}
inline Check one_of(std::vector<std::string> names) {
  Check c;
  c.choices = std::move(names);
  return c;
}

template <class Visitor>
void visit_fields(GeometryConfig& s, Visitor&& v) {
  v("tank_width", s.tank_width, positive(1e4));
  v("tank_height", s.tank_height, positive(1e4));
  v("column_width", s.column_width, non_negative(1e4));
  v("column_height", s.column_height, non_negative(1e4));
  v("wall_layers", s.wall_layers, between(1, 10));
  v("wall_thickness", s.wall_thickness, non_negative(20));
  v("domain_margin", s.domain_margin, non_negative(1e4));
}

template <class Visitor>
void visit_fields(ParticlesConfig& s, Visitor&& v) {
  v("l0", s.l0, positive(1.0));
  v("file", s.file, any());
}

template <class Visitor>
void visit_fields(FluidConfig& s, Visitor&& v) {
  v("density", s.density, positive(1e5));
  v("viscosity", s.viscosity, non_negative(1e3));
}

template <class Visitor>
void visit_fields(SoilConfig& s, Visitor&& v) {
  v("model", s.model, one_of({"none", "grains", "groups"}));
  v("rows", s.rows, between(1, 1000));
  v("diameter", s.diameter, positive(10.0));
  v("density", s.density, positive(1e5));
  v("member_diameter", s.member_diameter, positive(10.0));
  v("centre_x", s.centre_x, any());
  v("viscosity", s.viscosity, non_negative(1e3));
  v("perturbation", s.perturbation, non_negative(0.5));
  v("seed", s.seed, non_negative(1e9));
  v("settle_time", s.settle_time, non_negative(100.0));
  v("base_y", s.base_y, non_negative(1e4));
  v("gap", s.gap, non_negative(10.0));
  v("fixed", s.fixed, any());
}

template <class Visitor>
void visit_fields(TimeConfig& s, Visitor&& v) {
  v("end", s.end, positive(1e6));
  v("adaptive", s.adaptive, any());
  v("courant", s.courant, positive(1.0));
  v("dt_max", s.dt_max, positive(1.0));
  v("dt", s.dt, positive(1.0));
  v("max_steps", s.max_steps, non_negative(1e9));
  v("alternate_threads", s.alternate_threads, non_negative(1e9)); // thread_alternation.hpp
}

template <class Visitor>
void visit_fields(PoliciesConfig& s, Visitor&& v) {
  v("radius", s.radius, one_of(policy_names("radius")));
  v("weight", s.weight, one_of(policy_names("weight")));
  v("gradient", s.gradient, one_of(policy_names("gradient")));
  v("divergence", s.divergence, one_of(policy_names("divergence")));
  v("laplacian", s.laplacian, one_of(policy_names("laplacian")));
  v("free_surface", s.free_surface, one_of(policy_names("free_surface")));
  v("constraint", s.constraint, one_of(policy_names("constraint")));
  v("collision", s.collision, one_of(policy_names("collision")));
  v("ppe_density", s.ppe_density, one_of(policy_names("ppe_density")));
  v("negative_pressure", s.negative_pressure, one_of(policy_names("negative_pressure")));
  v("surface_pressure", s.surface_pressure, one_of(policy_names("surface_pressure")));
  v("soil_pressure", s.soil_pressure, one_of(policy_names("soil_pressure")));
  v("soil_boundary", s.soil_boundary, one_of(policy_names("soil_boundary")));
  v("shifting", s.shifting, one_of(policy_names("shifting")));
  v("escape", s.escape, one_of(policy_names("escape")));
  v("wall_penetration", s.wall_penetration, one_of(policy_names("wall_penetration")));
  v("re_n", s.re_n, between(1.0, 10.0));
  v("re_lap", s.re_lap, between(1.0, 10.0));
  v("neighbour_skin", s.neighbour_skin, between(0.0, 4.0));
  // Each policy's declared parameters; a key shared by two policies (area_c) is visited once per
  // policy, so a value read sets both and resolved.toml writes it once.
  std::apply(
      [&](auto&... policy) {
        (for_each_parameter<std::remove_cvref_t<decltype(policy)>>([&](const auto& p) {
           v(p.key.data(), policy.*p.member, Check{p.min, p.max, p.min_exclusive});
         }),
         ...);
      },
      s.parameters);
}

template <class Visitor>
void visit_fields(SolverConfig& s, Visitor&& v) {
  v("name", s.name, one_of(policy_names("solver")));
  v("method", s.method, one_of(solver_methods()));
  v("preconditioner", s.preconditioner, one_of(solver_preconditioners()));
  v("tolerance", s.tolerance, positive(1.0));
  v("max_iterations", s.max_iterations, between(1, 1e8));
  v("warm_start", s.warm_start, any());
  v("on_failure", s.on_failure, one_of({"stop", "warn"}));
  v("petsc_options", s.petsc_options, any());
  v("dump_time", s.dump_time, any());
}

template <class Visitor>
void visit_fields(DemConfig& s, Visitor&& v) {
  v("kn", s.kn, positive(1e12));
  v("kt_ratio", s.kt_ratio, non_negative(10.0));
  v("restitution", s.restitution, between(0.01, 1.0));
  v("friction", s.friction, non_negative(10.0));
  v("wall_kn", s.wall_kn, positive(1e12));
  v("wall_kt_ratio", s.wall_kt_ratio, non_negative(10.0));
  v("wall_restitution", s.wall_restitution, between(0.01, 1.0));
  v("wall_friction", s.wall_friction, non_negative(10.0));
  v("rolling_friction", s.rolling_friction, non_negative(10.0));
  v("dt_fraction", s.dt_fraction,
    between(1e-4, DemParameters::max_dt_fraction)); // resolves the contact
  v("max_overlap", s.max_overlap, positive(1.0));
}

template <class Visitor>
void visit_fields(OutputConfig& s, Visitor&& v) {
  v("timeseries_interval", s.timeseries_interval, positive(1e6));
  v("snapshot_interval", s.snapshot_interval, non_negative(1e6));
  v("snapshot_times", s.snapshot_times, non_negative(1e6));
  v("progress", s.progress, any());
  v("front_reference", s.front_reference, any());
  v("residual_reference", s.residual_reference, any());
  v("hydrostatic_window", s.hydrostatic_window, positive(1e6));
  v("checkpoint_steps", s.checkpoint_steps, non_negative(1e9));
  v("checkpoint_seconds", s.checkpoint_seconds, non_negative(1e9));
}

template <class Visitor>
void visit_fields(ProbeConfig& s, Visitor&& v) {
  v("name", s.name, any());
  v("x", s.x, any());
  v("y", s.y, any());
}

// Every table section of a RunConfig, by name, in file order.
template <class Visitor>
void visit_sections(RunConfig& c, Visitor&& v) {
  v("geometry", c.geometry);
  v("particles", c.particles);
  v("fluid", c.fluid);
  v("soil", c.soil);
  v("time", c.time);
  v("policies", c.policies);
  v("solver", c.solver);
  v("dem", c.dem);
  v("output", c.output);
}

} // namespace mpslab
