#include "experiments/src/run_setup.hpp"

#include "experiments/src/checkpoint.hpp"
#include "experiments/src/output_files.hpp"
#include "experiments/src/particle_file.hpp"
#include "experiments/src/resource_limits.hpp"
#include "experiments/src/run_folder.hpp"
#include "experiments/src/scenario.hpp"
#include "experiments/src/step_settings.hpp"
#include "linear_solvers/linear_solver.hpp"
#include "linear_solvers/petsc_session.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <new>

namespace mpslab {
namespace {

// Reads the whole checkpoint into the run's objects; a payload that does not fit is refused.
void load_checkpoint(const RunConfig& config, const std::string& folder, RunSetup& s) {
  const std::string path = folder + "/checkpoint.bin";
  StateReader in = read_checkpoint(path, config);
  try {
    in.get(s.series_bytes);
    in.get(s.series_hash);
    double time = 0.0;
    long steps = 0;
    loop_fields(in, time, steps, s.loop, s.last);
    load_cloud(in, s.simulation->cloud());
    s.simulation->step().load(in);
    s.record->load(in);
    s.soil->load(in, folder);
    in.get(s.snapshot_entries);
    in.get(s.snapshot_hashes);
    if (s.snapshot_hashes.size() != s.snapshot_entries.size())
      throw std::runtime_error("a hash for every snapshot expected");
    if (!in.done())
      throw std::runtime_error(fmt::format("{} bytes left over after the state", in.remaining()));
    s.simulation->set_clock(time, steps);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: the checkpoint does not fit this run: {}", path, e.what()));
  }
  // What the resumed run continues must be what the checkpoint saw: the time series up to its
  // point, and every snapshot written before it.
  check_written_prefix(folder + "/timeseries.csv", s.series_bytes, s.series_hash,
                       "the time series");
  std::error_code ec;
  for (std::size_t k = 0; k < s.snapshot_entries.size(); ++k) {
    const std::string file = folder + "/" + s.snapshot_entries[k].second;
    const auto bytes = std::filesystem::file_size(file, ec);
    if (ec)
      throw InputError(fmt::format("{}: missing, expected the snapshot the interrupted run wrote "
                                   "at t = {:g} s",
                                   file, s.snapshot_entries[k].first));
    if (file_prefix_hash(file, bytes) != s.snapshot_hashes[k])
      throw InputError(fmt::format("{}: differs from the snapshot the interrupted run wrote (the "
                                   "FNV-1a hashes differ): expected the file as it was written",
                                   file));
  }
}

ParticleCloud<2> checked_cloud(const RunConfig& config, std::uint64_t max_memory) {
  check_run_memory(estimated_particles(config), max_memory,
                   config.source_path + ": [geometry] and particles.l0");
  ParticleCloud<2> cloud = build_scenario(config);
  check_run_memory(static_cast<double>(cloud.size()), max_memory,
                   config.particles.file.empty() ? config.source_path : config.particles.file);
  return cloud;
}

// PETSc reads solver.petsc_options only when it sets a solver up: a KSP or PC type it does not
// know would stop the run at its first step. A solver set up on a 2 x 2 matrix finds them first.
void check_petsc_options(const RunConfig& config, const LinearSolverSettings& settings) {
  if (config.solver.name.rfind("petsc", 0) != 0 || !PetscSession::active())
    return;
  SparseMatrix trial(2, 2);
  trial.insert(0, 0) = 2.0;
  trial.insert(1, 1) = 2.0;
  trial.makeCompressed();
  try {
    make_linear_solver(settings)->compute(trial, MatrixSymmetry::symmetric);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: key 'solver.petsc_options' ({}): PETSc cannot set a solver "
                                 "up with them ({}): expected KSP and PC types and options that "
                                 "PETSc knows, e.g. -ppe_ksp_type gmres -ppe_pc_type ilu",
                                 config.source_path, fmt::join(config.solver.petsc_options, " "),
                                 e.what()));
  }
}

void prepare(const RunConfig& config, const std::string& folder, const RunOptions& options,
             RunSetup& s) {
  if (options.resume)
    s.from_checkpoint = check_resume_folder(folder) == ResumeFrom::checkpoint;
  else
    check_new_run_folder(folder, options.overwrite);
  s.cloud = checked_cloud(config, options.max_memory);
  s.record = std::make_unique<RunRecord>(config, s.cloud);
  const double wall_thickness =
      wall_layer_count(config.geometry, config.policies.re_lap) * config.particles.l0;
  s.settings = mps_settings(config, wall_thickness);
  check_petsc_options(config, s.settings.solver);
  s.time_step = {config.time.adaptive, config.time.courant, config.time.dt_max, config.time.dt};
  s.integrator = make_soil_integrator(config, s.cloud); // validates the soil
  s.soil = std::make_unique<SoilCoupling>(config, s.cloud, s.integrator.get());
  if (s.from_checkpoint) {
    make_simulation(s);
    load_checkpoint(config, folder, s);
  } else {
    // Validates the policies against the particles; the run's step is made after the settling.
    const MpsStep check(s.settings, s.cloud);
  }
}

// Runs `check`, turning whatever it throws into an InputError that names where the input came from.
template <class Check>
void as_input_error(const RunConfig& config, Check&& check) {
  try {
    check();
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw InputError(fmt::format("{}: not enough memory to set the run up: expected a coarser "
                                 "particles.l0 or a smaller problem",
                                 config.source_path));
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind("DEM: ", 0) != 0)
      throw InputError(what);
    // The soil checks know particle indices, not files: name where the soil came from.
    if (!config.particles.file.empty())
      throw InputError(fmt::format("{}: {} (particles numbered from 0 in file order)",
                                   config.particles.file, what));
    throw InputError(fmt::format("{}: [soil] and [dem]: {}", config.source_path, what));
  } catch (const std::exception& e) { // a particle file, a front reference, ...
    throw InputError(e.what());
  }
}

} // namespace

void save_run_checkpoint(const std::string& folder, const RunConfig& config,
                         TimeSeriesWriter& series, const Simulation& simulation,
                         const LoopState& loop, const StepReport& last, const RunRecord& record,
                         SoilCoupling& soil, const SnapshotWriter& snapshots) {
  StateWriter out;
  out.put(series.bytes_written());
  out.put(series.hash());
  double time = simulation.time();
  long steps = simulation.steps();
  LoopState loop_copy = loop;
  StepReport last_copy = last;
  loop_fields(out, time, steps, loop_copy, last_copy);
  save_cloud(out, simulation.cloud());
  simulation.step().save(out);
  record.save(out);
  soil.save(out);
  out.put(snapshots.entries());
  out.put(snapshots.hashes());
  write_checkpoint(folder + "/checkpoint.bin", config, out);
}

void make_simulation(RunSetup& setup) {
  setup.simulation = std::make_unique<Simulation>(std::move(setup.cloud), setup.settings,
                                                  setup.time_step, std::move(setup.integrator));
}

RunSetup prepare_run(const RunConfig& config, const std::string& folder,
                     const RunOptions& options) {
  RunSetup s;
  as_input_error(config, [&] { prepare(config, folder, options, s); });
  return s;
}

void check_run_inputs(const RunConfig& config, std::uint64_t max_memory) {
  as_input_error(config, [&] {
    ParticleCloud<2> cloud = checked_cloud(config, max_memory);
    make_soil_integrator(config, cloud); // validates the soil
  });
}

} // namespace mpslab
