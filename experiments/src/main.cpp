// The mpslab command line (CLI11 lives in this one translation unit).
//   mpslab run CONFIG.toml [--out DIR] [--set section.key=value ...]   one simulation
//   mpslab list                                                      every policy per axis and every solver
//   mpslab --version
// Exit codes: 0 success, 2 bad input (nothing runs), 3 a fault during the run.
#include "experiments/src/build_info.hpp"
#include "experiments/src/commands.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace mpslab;
  CLI::App app{"mpslab: a testbed for MPS / EMPS particle methods, DEM soil and linear solvers"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", [] {
    const BuildInfo b = build_info();
    return "mpslab " + b.version + " (git " + b.git_revision + ", " + b.compiler + ", " + b.build_type + ")";
  });

  RunArguments run_args;
  CLI::App* run = app.add_subcommand("run", "run one simulation from a TOML config");
  run->add_option("config", run_args.config, "experiment config (TOML)")->required();
  run->add_option("--out", run_args.out, "run folder (default runs/<config name>-<UTC timestamp>/)");
  run->add_option("--set", run_args.overrides, "override a config key: section.key=value (repeatable)");
  run->allow_extras(); // PETSc options such as -ppe_ksp_type gmres pass through

  CLI::App* list = app.add_subcommand("list", "list every policy per axis and every linear solver");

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
  if (*list) return list_command(std::cout);
  std::cout << app.help();
  return 0;
}
