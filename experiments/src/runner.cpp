#include "experiments/src/runner.hpp"

#include "experiments/src/checkpoint.hpp"
#include "experiments/src/output_files.hpp"
#include "experiments/src/progress.hpp"
#include "experiments/src/run_folder.hpp"
#include "experiments/src/run_outputs.hpp"
#include "experiments/src/run_setup.hpp"
#include "experiments/src/stop_signals.hpp"
#include "experiments/src/thread_alternation.hpp"
#include "operators/alpha_shape.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

namespace mpslab {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

RunOutcome interrupted(const std::string& folder, const std::string& when) {
  return {130, folder,
          fmt::format("interrupted {}: resume with mpslab run --resume {}", when, folder)};
}

RunOutcome execute(const RunConfig& config, const std::string& folder, RunSetup& s,
                   Clock::time_point start);

} // namespace

RunOutcome run_simulation(const RunConfig& config, const std::string& folder,
                          const RunOptions& options) {
  const auto start = Clock::now();
  const StopSignals signals;
  RunSetup setup = prepare_run(config, folder, options); // InputError: nothing written
  if (stop_requested())
    return {130, folder, "interrupted before the run started: nothing was written"};
  // The folder is locked, then checked again: another process may have run in it since.
  if (!options.resume) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec); // its errors: prepare_new_run_folder's
  }
  std::unique_ptr<FolderLock> lock;
  if (std::filesystem::is_directory(folder)) {
    lock = std::make_unique<FolderLock>(folder);
    if (!options.resume)
      check_new_run_folder(folder, options.overwrite);
    else if ((check_resume_folder(folder) == ResumeFrom::checkpoint) != setup.from_checkpoint)
      throw InputError(
          fmt::format("--resume {}: the folder changed while the run was set up", folder));
  }
  try {
    if (setup.from_checkpoint) {
      std::error_code ec;
      std::filesystem::remove(folder + "/summary.json", ec);
      if (ec)
        throw std::runtime_error(
            fmt::format("{}/summary.json: cannot remove ({})", folder, ec.message()));
    } else {
      prepare_new_run_folder(folder);
      write_file_atomically(folder + "/resolved.toml", to_toml(config));
    }
    return execute(config, folder, setup, start);
  } catch (const InputError&) { // the folder could not be made: nothing was written
    throw;
  } catch (const std::exception& e) {
    const std::string reason = e.what();
    try {
      setup.record->write_summary(folder + "/summary.json", "failed", reason);
    } catch (const std::exception&) {
      write_failure_summary(folder, config.name, reason);
    }
    return {3, folder, reason};
  }
}

namespace {

RunOutcome execute(const RunConfig& config, const std::string& folder, RunSetup& s,
                   Clock::time_point start) {
  const double l0 = config.particles.l0;
  RunRecord& record = *s.record;
  SoilCoupling& soil = *s.soil;
  LoopState& loop = s.loop;
  StepReport& last = s.last;
  if (s.from_checkpoint) {
    soil.reopen();
  } else {
    if (!soil.start(config, s.cloud, folder, stop_flag()))
      return interrupted(folder, "during the dry settling, before any output");
    if (stop_requested())
      return interrupted(folder, "during start-up, before any output");
    make_simulation(s);
  }
  Simulation& simulation = *s.simulation;
  ParticleCloud<2>& cloud = simulation.cloud();
  MpsStep<2>& step = simulation.step();
  record.describe_solver(step);
  for (const double at : config.output.snapshot_times)
    if (at > config.time.end + 1e-12 && !s.from_checkpoint)
      record.warn(fmt::format("output.snapshot_times: {:g} s is beyond time.end = {:g} s, no "
                              "snapshot is written there",
                              at, config.time.end));
  const std::vector<std::string> columns = series_columns(config);
  TimeSeriesWriter series =
      s.from_checkpoint
          ? TimeSeriesWriter(folder + "/timeseries.csv", columns, s.series_bytes, s.series_hash)
          : TimeSeriesWriter(folder + "/timeseries.csv", columns);
  SnapshotWriter snapshots(folder, "snapshot");
  const std::vector<double> snapshot_at = snapshot_times(config.output, config.time.end);
  const double interval = config.output.timeseries_interval;
  double output_seconds = 0.0;

  auto write_row = [&](double t, double dt) {
    const std::vector<double> row = series_row(config, cloud, soil, last, loop.escaped, t, dt);
    series.write(row);
    record.add_row(row);
    soil.write_records(t);
  };
  auto due_snapshots = [&](double t) {
    const auto t0 = Clock::now();
    write_due_snapshots(snapshots, snapshot_at, loop.next_snapshot, cloud, step, t);
    output_seconds += seconds_since(t0);
  };

  Progress progress(config.output.progress, config.time.end);
  auto save_checkpoint = [&] {
    save_run_checkpoint(folder, config, series, simulation, loop, last, record, soil, snapshots);
  };
  if (s.from_checkpoint) {
    snapshots.restore(s.snapshot_entries, s.snapshot_hashes);
  } else {
    loop.initial_area =
        alpha_shape_area(fluid_positions(cloud),
                         std::get<AlphaShapeSurface>(config.policies.parameters).alpha_radius * l0);
    write_row(0.0, 0.0);
    ++loop.next_row;
    due_snapshots(0.0);
  }
  ThreadAlternation alternation(config.time.alternate_threads);
  auto last_checkpoint = Clock::now();
  const auto loop_start = Clock::now();
  ParticleCloud<2> last_good = cloud;
  RunOutcome outcome{0, folder, ""};
  try {
    while (simulation.time() < config.time.end - 1e-12 &&
           (config.time.max_steps == 0 || simulation.steps() < config.time.max_steps)) {
      double target = std::min(config.time.end, loop.next_row * interval);
      if (loop.next_snapshot < snapshot_at.size())
        target = std::min(target, snapshot_at[loop.next_snapshot]);
      const double dt = simulation.next_time_step(target);
      last_good = cloud;
      loop.particle_steps += static_cast<double>(cloud.size());
      const long step_index = simulation.steps();
      alternation.begin_step(step_index, step.times());
      const double soil_time = simulation.soil() ? simulation.soil()->time() : 0.0;
      last = simulation.advance(dt);
      soil.record_step(soil_time, dt);
      alternation.end_step(step_index, static_cast<double>(cloud.size()), step.times());
      const double t = simulation.time();
      const long steps = simulation.steps();
      if (config.solver.dump_time >= 0 && !loop.dumped && t >= config.solver.dump_time - 1e-12) {
        dump_ppe_system(folder, step);
        loop.dumped = true;
      }
      loop.escaped += last.escaped;
      loop.wall_reflections += last.wall_reflections;
      record.add_step(last, dt);
      if (!last.solve.converged)
        record.warn(fmt::format("step {} t = {:.6g} s: PPE not converged (residual {:.3g})", steps,
                                t, last.solve.relative_residual));
      const auto t0 = Clock::now();
      if (t >= loop.next_row * interval - 1e-9) {
        write_row(t, dt);
        while (loop.next_row * interval <= t + 1e-9)
          ++loop.next_row;
      }
      output_seconds += seconds_since(t0);
      due_snapshots(t);
      progress.update(t, steps);
      const bool by_steps =
          config.output.checkpoint_steps > 0 && steps % config.output.checkpoint_steps == 0;
      const bool by_time = config.output.checkpoint_seconds > 0 &&
                           seconds_since(last_checkpoint) >= config.output.checkpoint_seconds;
      if (by_steps || by_time || stop_requested()) {
        save_checkpoint();
        last_checkpoint = Clock::now();
      }
      if (stop_requested()) {
        progress.finish();
        series.close();
        soil.close();
        return interrupted(folder,
                           fmt::format("at t = {:.6g} s, step {} (checkpoint written)", t, steps));
      }
    }
  } catch (const std::exception& fault) {
    outcome = {3, folder, fault.what()};
    try {
      snapshots.write(last_good, simulation.time(), {});
    } catch (const std::exception& e) {
      outcome.message +=
          fmt::format(" (and the last good state could not be written: {})", e.what());
    }
  }
  progress.finish();
  alternation.finish();
  const double loop_seconds = seconds_since(loop_start) - output_seconds;
  if (outcome.exit_code == 0 && (snapshot_at.empty() || loop.next_snapshot < snapshot_at.size()))
    due_snapshots(simulation.time());
  close_outputs(series, soil, outcome);
  step.release_work_memory(); // the final alpha shape must not add to the peak memory of a step
  record.finish(cloud, step, soil,
                {simulation.time(), simulation.steps(), loop.escaped, loop.wall_reflections,
                 seconds_since(start), loop_seconds, output_seconds, loop.particle_steps,
                 loop.initial_area, simulation.soil_seconds()});
  record.add_timing("alternating", alternation.summary());
  record.write_summary(folder + "/summary.json", outcome.exit_code == 0 ? "completed" : "failed",
                       outcome.message);
  return outcome;
}

} // namespace
} // namespace mpslab
