#include "experiments/src/commands.hpp"

#include "experiments/src/config.hpp"
#include "experiments/src/config_validation.hpp"
#include "experiments/src/policy_names.hpp"
#include "experiments/src/resource_limits.hpp"
#include "experiments/src/run_folder.hpp"
#include "experiments/src/run_setup.hpp"
#include "experiments/src/runner.hpp"
#include "experiments/src/sweep.hpp"
#include "linear_solvers/petsc_session.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

namespace mpslab {

int run_command(const RunArguments& args, int& argc, char**& argv) {
  catch_stop_signals();
  RunConfig config;
  RunOptions options;
  try {
    if (!args.resume.empty() && (!args.config.empty() || !args.overrides.empty()))
      throw ConfigError(
          "--resume DIR takes the config from DIR/resolved.toml: give no config and no --set");
    if (!args.resume.empty() && !args.out.empty())
      throw ConfigError(fmt::format("--resume {} continues the run in its own folder: expected no "
                                    "--out (got --out {})",
                                    args.resume, args.out));
    if (!args.resume.empty() && args.overwrite)
      throw ConfigError("--overwrite starts a new run: expected it without --resume");
    if (args.resume.empty() && args.config.empty())
      throw ConfigError("expected a config file (or --resume DIR)");
    if (!args.resume.empty()) {
      std::error_code ec;
      if (!std::filesystem::exists(args.resume, ec))
        throw ConfigError(fmt::format("--resume {}: no such run folder", args.resume));
      if (!std::filesystem::is_directory(args.resume, ec))
        throw ConfigError(
            fmt::format("--resume {}: expected a run folder, got a file", args.resume));
    }
    options.resume = !args.resume.empty();
    options.overwrite = args.overwrite;
    if (!args.max_memory.empty())
      options.max_memory = parse_byte_count(args.max_memory, "--max-memory");
    config = load_config(args.resume.empty() ? args.config : args.resume + "/resolved.toml",
                         args.overrides);
    bool after_option = false;
    for (const auto& extra : args.extras) {
      const bool option = extra.size() > 1 && extra[0] == '-' &&
                          !std::isdigit(static_cast<unsigned char>(extra[1]));
      if (option && extra.rfind("-ppe_", 0) != 0)
        throw ConfigError(
            fmt::format("unknown option '{}' (PETSc options must start with -ppe_)", extra));
      if (!option && !after_option)
        throw ConfigError(fmt::format("unexpected argument '{}'", extra));
      config.solver.petsc_options.push_back(extra);
      after_option = option;
    }
    if (!config.solver.petsc_options.empty() && config.solver.name.rfind("petsc", 0) != 0)
      throw ConfigError(fmt::format(
          "PETSc options ({}) given with solver.name = '{}': expected a petsc solver, or no "
          "PETSc options",
          fmt::join(config.solver.petsc_options, " "), config.solver.name));
    if (const std::string why = petsc_option_conflict(config); !why.empty())
      throw ConfigError("PETSc options: " + why);
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  // PETSc (and MPI) only when asked for: its start-up costs about half a second.
  std::unique_ptr<PetscSession> petsc;
  if (config.solver.name.rfind("petsc", 0) == 0 || std::getenv("OMPI_COMM_WORLD_SIZE"))
    petsc = std::make_unique<PetscSession>(argc, argv);
  std::string folder = !args.resume.empty() ? args.resume
                       : args.out.empty()   ? default_run_folder(config.name)
                                            : args.out;
  const bool writer = mpi_rank() == 0;
  if (!writer) // other ranks compute the same run for the distributed solve; only rank 0 writes
    folder = (std::filesystem::temp_directory_path() /
              fmt::format("mpslab-rank{}-{}", mpi_rank(), getpid()))
                 .string();
  try {
    const RunOutcome outcome = run_simulation(config, folder, options);
    if (!writer) {
      std::error_code ec;
      std::filesystem::remove_all(folder, ec);
    }
    if (outcome.exit_code == 130) {
      std::cerr << outcome.message << "\n";
      return 130;
    }
    if (outcome.exit_code != 0) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(folder + "/summary.json", ec))
        std::cerr << "error: run failed: " << outcome.message << "\n  see " << folder
                  << "/summary.json (\"status\": \"failed\")\n";
      else
        std::cerr << "error: run failed: " << outcome.message << "\n  and no " << folder
                  << "/summary.json could be written\n";
      return outcome.exit_code;
    }
    if (writer)
      std::cout << "run complete: " << folder << "\n";
    return 0;
  } catch (const InputError& e) { // found before anything was written
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

int list_command(std::ostream& out) {
  for (const auto& axis : policy_catalogue()) {
    out << axis.axis << ":\n";
    for (const auto& e : axis.entries) {
      out << fmt::format("  {:<20} {}\n", e.name, e.description);
      for (const auto& p : e.parameters)
        out << fmt::format("      policies.{}\n", p);
    }
  }
  return 0;
}

int sweep_command(const SweepArguments& args) {
  SweepOptions options;
  SweepPlan plan;
  try {
    parse_shard(args.shard, options.shard_index, options.shard_count);
    plan = load_sweep(args.sweep, args.overrides, &std::cout,
                      [](const RunConfig& config) { check_run_inputs(config, 0); });
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  options.folder = args.out;
  options.jobs = args.jobs;
  options.extra_overrides = args.overrides;
  options.mpslab = std::filesystem::read_symlink("/proc/self/exe").string();
  try {
    const int failed = run_sweep(plan, options);
    return failed < 0 ? 130 : failed == 0 ? 0 : 3;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

} // namespace mpslab
