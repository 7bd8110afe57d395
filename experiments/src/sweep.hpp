// Ablation sweeps (docs/architecture.md "Config, runs, outputs"; automan's habit): a base config
// plus lists of values for any keys, expanded into their Cartesian product, minus excluded
// combinations.
//
//   base = "../dam_break/dam_break.toml"         # relative to the sweep file
//   [sweep]
//   "policies.constraint" = ["density", "divergence"]
//   "particles.l0" = [0.01, 0.005]
//   [[exclude]]                                   # optional: every combination matching all keys
//   is left out "policies.constraint" = "divergence" "particles.l0" = 0.005
//
// Every run is its own process (`mpslab run`), in a folder named from its parameters (a name longer
// than max_run_folder_name is cut and given a hash of the whole; sweep_parameters.txt in the folder
// lists them all); a run whose summary.json has a status and whose resolved.toml equals the config
// the sweep would run now is skipped, so a killed sweep resumes and another --set reruns; a failed
// run is recorded with its error and the others go on. A run folder is locked while its run goes
// on, so two sweeps over one folder never run the same combination twice at once.
// `--shard k/n` runs the combinations with index = k - 1 (mod n): a cluster job array splits a
// sweep.
#pragma once

#include "experiments/src/config.hpp"

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace mpslab {

struct SweepRun {
  std::string name;                   // folder name, e.g. "constraint=density,l0=0.01"
  std::vector<std::string> overrides; // "policies.constraint=\"density\"", ...
  std::vector<std::string> values;    // the swept values as written, one per key
  std::string resolved;               // the run's resolved.toml (the base, the overrides)
};

constexpr double max_sweep_runs = 10000;         // combinations of one sweep file
constexpr std::size_t max_run_folder_name = 200; // bytes; filesystems allow 255

struct SweepPlan {
  std::string name;              // the sweep file's stem
  std::string base;              // base config path
  std::vector<std::string> keys; // swept keys, file order
  std::vector<SweepRun> runs;    // the whole product minus exclusions, in a stable order
};

// Parses and validates the sweep file: unknown keys, empty lists, wrong types, a value twice on one
// axis, a malformed [[exclude]] or one that matches nothing, and more than max_sweep_runs
// combinations fail here (ConfigError), before anything runs; every combination is checked against
// the base config, two runs may not resolve to one config, and a --set may not override a key
// swept over several values. `log` hears the combination count before the combinations are
// checked. `check_run`, when given, is called once per distinct scenario (geometry, particles,
// fluid, soil, dem) with a run's config, e.g. run_setup.hpp's check_run_inputs; what it throws
// (ConfigError, InputError) becomes a ConfigError naming the run.
SweepPlan load_sweep(const std::string& path, const std::vector<std::string>& extra_overrides = {},
                     std::ostream* log = nullptr,
                     const std::function<void(const RunConfig&)>& check_run = {});

// The run in `folder` is finished and was run with `resolved` (so it can be reused).
bool finished_run(const std::string& folder, const std::string& resolved);

struct SweepOptions {
  std::string folder; // default runs/<sweep name>
  int jobs = 1;
  int shard_index = 1, shard_count = 1;
  std::string mpslab; // the executable that runs one config
  std::vector<std::string> extra_overrides;
};

// Parses "k/n" (whole numbers, 1 <= k <= n, nothing else); throws ConfigError.
void parse_shard(const std::string& text, int& k, int& n);

// Runs this shard's missing runs, then writes results.csv and results.md over every finished run of
// the plan. Returns the number of failed runs of this invocation.
int run_sweep(const SweepPlan& plan, const SweepOptions& options);

// results.csv / results.md from the run folders (also usable on its own).
void write_sweep_results(const SweepPlan& plan, const std::string& folder);

} // namespace mpslab
