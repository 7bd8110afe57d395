// Checks that involve more than one key (a column larger than the tank, a pile that does not fit,
// ...). fail(key, message) reports the key to blame; it does not return.
#pragma once

#include "experiments/src/config.hpp"

#include <functional>
#include <string>

namespace mpslab {

using ConfigFailure = std::function<void(const std::string& key, const std::string& message)>;

void validate_config(const RunConfig& config, const ConfigFailure& fail);

// The floor of any time step or output interval, and the most steps (fixed dt, or end / dt_max),
// time-series rows, snapshots and probes a run may ask for (time_validation.cpp).
constexpr double min_time_step = 1e-9; // s
constexpr double max_steps = 1e8;
constexpr double max_series_rows = 1e6;
constexpr double max_snapshots = 1e4;
constexpr double max_probes = 1e3;
void validate_time_and_output(const RunConfig& config, const ConfigFailure& fail);

// The solver's registry entry from solver.name or from solver.method and solver.preconditioner,
// whichever were given at the highest level (source(key): 0 = default, 1 = the config file, 2 = a
// --set): an override of any of them replaces the file's choice. Given at one level, name and the
// pair must agree. Leaves all three filled in (solver_validation.cpp).
void resolve_solver_choice(SolverConfig& solver,
                           const std::function<int(const std::string&)>& source,
                           const ConfigFailure& fail);

// Why solver.petsc_options cannot solve the PPE of these policies (a symmetric-only KSP or PC on a
// general matrix), or "" (solver_validation.cpp).
std::string petsc_option_conflict(const RunConfig& config);

} // namespace mpslab
