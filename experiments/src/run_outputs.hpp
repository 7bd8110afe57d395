// Pieces of a run's outputs (docs/architecture.md "Config, runs, outputs"): the time-series
// columns, the snapshot times, the PPE system dump, closing the files.
#pragma once

#include "experiments/src/config.hpp"
#include "experiments/src/output_files.hpp"
#include "experiments/src/runner.hpp"
#include "experiments/src/soil_coupling.hpp"
#include "methods/mps_step.hpp"

#include <string>
#include <vector>

namespace mpslab {

// The columns of timeseries.csv, the probes' pressures last.
std::vector<std::string> series_columns(const RunConfig& config);
// One row of timeseries.csv at time t after a step of dt (series_columns' order).
std::vector<double> series_row(const RunConfig& config, const ParticleCloud<2>& cloud,
                               const SoilCoupling& soil, const StepReport& last,
                               std::size_t escaped, double t, double dt);
// Writes the snapshots due by time t (those of `times` from index `next` on), advancing `next`.
void write_due_snapshots(SnapshotWriter& snapshots, const std::vector<double>& times,
                         std::size_t& next, const ParticleCloud<2>& cloud, const MpsStep<2>& step,
                         double t);

// The listed snapshot times and those of the interval (bounded in number by the config checks),
// sorted, without repeats.
std::vector<double> snapshot_times(const OutputConfig& output, double end);

// The PPE system of the last step, for outside tools and the solver tests (Matrix Market), and the
// lattice order of its rows (0-based row numbers) that the solver was told.
void dump_ppe_system(const std::string& folder, const MpsStep<2>& step);

// The positions of the fluid particles.
std::vector<Vec<2>> fluid_positions(const ParticleCloud<2>& cloud);

// Closes the time series and soil.csv; after a fault, a failure to close is added to its reason
// (a failure after a clean run throws, naming the file).
void close_outputs(TimeSeriesWriter& series, SoilCoupling& soil, RunOutcome& outcome);

} // namespace mpslab
