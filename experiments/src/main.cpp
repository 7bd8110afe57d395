// The mpslab command line (CLI11 lives in this one translation unit).
//   mpslab run CONFIG.toml [--out DIR] [--set section.key=value ...]   one simulation
//   mpslab run CONFIG.toml --out DIR --overwrite          replace the run DIR holds
//   mpslab run --resume DIR                              continue from DIR/checkpoint.bin
//   mpslab list                                          every policy per axis and every solver
//   mpslab operators CLOUD.csv --policy axis=name ... --out VALUES.csv
//                                                        operators on a hand-made cloud
//   mpslab sweep SWEEP.toml [--out DIR] [--jobs N] [--shard k/n]   an ablation sweep
//   mpslab --version
// Exit codes: 0 success, 2 bad input (nothing runs), 3 a fault during the run, 130 interrupted.
// No exception leaves main: one handler at the top turns any into a message and exit code 3.
#include "experiments/src/build_info.hpp"
#include "experiments/src/commands.hpp"
#include "experiments/src/operators_command.hpp"

#include <CLI/CLI.hpp>

#include <csignal>
#include <exception>
#include <iostream>

namespace {

int run_main(int argc, char** argv) {
  using namespace mpslab;
  CLI::App app{"mpslab: a testbed for MPS / EMPS particle methods, DEM soil and linear solvers"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", [] {
    const BuildInfo b = build_info();
    return "mpslab " + b.version + " (git " + b.git_revision + ", " + b.compiler + ", " +
           b.build_type + ")";
  });

  RunArguments run_args;
  CLI::App* run = app.add_subcommand("run", "run one simulation from a TOML config");
  run->add_option("config", run_args.config, "experiment config (TOML)");
  run->add_option("--resume", run_args.resume, "continue the run in DIR from its checkpoint.bin");
  run->add_option("--out", run_args.out,
                  "run folder (default runs/<config name>-<UTC timestamp>/)");
  run->add_option("--set", run_args.overrides,
                  "override a config key: section.key=value (repeatable)");
  run->add_flag("--overwrite", run_args.overwrite,
                "with --out: replace the run the folder holds (removed once the config is valid)");
  run->add_option("--max-memory", run_args.max_memory,
                  "refuse a run estimated to need more, e.g. 8G (default: the memory available)");
  run->allow_extras(); // PETSc options such as -ppe_ksp_type gmres pass through

  CLI::App* list = app.add_subcommand("list", "list every policy per axis and every linear solver");

  OperatorsCommandArguments op_args;
  CLI::App* ops =
      app.add_subcommand("operators", "evaluate every operator on a particle cloud (CSV)");
  ops->add_option("cloud", op_args.cloud_path,
                  "cloud CSV with columns x, y, diameter, kind, u, v, p")
      ->required();
  ops->add_option("--policy", op_args.policies,
                  "axis=name or parameter=value, e.g. radius=averaged (repeatable)");
  ops->add_option("--out", op_args.out_path, "output CSV (default: standard output)");
  ops->add_option("--l0", op_args.l0,
                  "l0 for the uniform radius (default: the smallest fluid diameter)");

  SweepArguments sweep_args;
  CLI::App* sweep =
      app.add_subcommand("sweep", "run the Cartesian product of a sweep file (resumable)");
  sweep
      ->add_option("sweep", sweep_args.sweep,
                   "sweep file: base = CONFIG plus a [sweep] table of lists")
      ->required();
  sweep->add_option("--out", sweep_args.out, "sweep folder (default runs/<sweep name>/)");
  sweep
      ->add_option("--jobs", sweep_args.jobs,
                   "runs at once on this machine (each with OMP_NUM_THREADS=1)")
      ->check(CLI::Range(1, 256));
  sweep->add_option("--shard", sweep_args.shard,
                    "k/n: run only the k-th of n slices (cluster job arrays)");
  sweep->add_option("--set", sweep_args.overrides,
                    "override a key in every run: section.key=value");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*run) {
    run_args.extras = run->remaining();
    return run_command(run_args, argc, argv);
  }
  if (*list)
    return list_command(std::cout);
  if (*sweep)
    return sweep_command(sweep_args);
  if (*ops)
    return run_operators_command(op_args, std::cout, std::cerr);
  std::cout << app.help();
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported as a failed write,
  // instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    const int code = run_main(argc, argv);
    // What a command prints (mpslab list, mpslab operators without --out) is its result: a failed
    // write to standard output is a failure, not a success.
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "error: cannot write to standard output\n";
      return code == 0 ? 3 : code;
    }
    return code;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "error: an unknown failure\n";
  }
  return 3;
}
