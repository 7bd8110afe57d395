// The first phase of a run: everything is read and checked, nothing written or deleted
// (docs/architecture.md "Reliability design"). The particles are built or read, the soil and the
// policies validated against them, the memory estimated, the folder checked, and a resumed run's
// checkpoint read in full (format, checksum, config) together with the files it continues.
// Any failure here is bad input: InputError (exit code 2), the folder as it was.
#pragma once

#include "experiments/src/config.hpp"
#include "experiments/src/output_files.hpp"
#include "experiments/src/run_record.hpp"
#include "experiments/src/soil_coupling.hpp"
#include "methods/simulation.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mpslab {

struct RunOptions {
  bool resume = false;          // continue from <folder>/checkpoint.bin
  bool overwrite = false;       // a new run may replace the run the folder holds
  std::uint64_t max_memory = 0; // bytes a run may need; 0 = the memory available
};

// What the step loop carries from one step to the next besides the simulation's clock (all of it
// goes into a checkpoint).
struct LoopState {
  long next_row = 0;
  std::size_t next_snapshot = 0;
  std::size_t escaped = 0;
  std::size_t wall_reflections = 0;
  double particle_steps = 0.0;
  double initial_area = 0.0;
  bool dumped = false; // the PPE system was written (solver.dump_time)
};

// The simulation's clock, the loop state and the last step's figures (the next time-series row
// shows them), saved and loaded alike.
template <class Archive, class Loop, class Report>
void loop_fields(Archive& a, double& time, long& steps, Loop& loop, Report& last) {
  a.io(time, steps, loop.next_row, loop.next_snapshot, loop.escaped, loop.wall_reflections,
       loop.particle_steps, loop.initial_area, loop.dumped);
  a.io(last.solve.iterations, last.solve.relative_residual, last.unknowns, last.surface);
}

struct RunSetup {
  bool from_checkpoint = false; // false: a new run, or a resume of a run stopped before any output
  // A new run's particles and soil integrator until the dry settling; then moved into `simulation`.
  ParticleCloud<2> cloud;
  std::unique_ptr<SoilIntegrator> integrator;
  MpsSettings settings;
  TimeStepSettings time_step;
  std::unique_ptr<RunRecord> record;
  std::unique_ptr<SoilCoupling> soil;
  std::unique_ptr<Simulation> simulation; // from a checkpoint: loaded; a new run makes it after
                                          // settling (make_simulation)
  LoopState loop;
  StepReport last;
  std::uintmax_t series_bytes = 0;
  std::uint64_t series_hash = 0;
  std::vector<std::pair<double, std::string>> snapshot_entries;
  std::vector<std::uint64_t> snapshot_hashes;
};

// Moves the setup's particles and soil integrator into its simulation.
void make_simulation(RunSetup& setup);

// Writes <folder>/checkpoint.bin: what load_checkpoint (prepare_run with --resume) reads back, in
// the same order.
void save_run_checkpoint(const std::string& folder, const RunConfig& config,
                         TimeSeriesWriter& series, const Simulation& simulation,
                         const LoopState& loop, const StepReport& last, const RunRecord& record,
                         SoilCoupling& soil, const SnapshotWriter& snapshots);

RunSetup prepare_run(const RunConfig& config, const std::string& folder, const RunOptions& options);

// The checks of the first phase that need no folder (a sweep makes them for every run before any
// runs): the memory estimated, the particles built or read and checked, the soil validated.
// Throws InputError.
void check_run_inputs(const RunConfig& config, std::uint64_t max_memory);

} // namespace mpslab
