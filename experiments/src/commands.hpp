// The subcommands behind the command line, as plain functions (testable without CLI11). Each returns the exit
// code: 0 success, 2 bad input (nothing runs), 3 a fault during a run.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace mpslab {

struct RunArguments {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  std::vector<std::string> extras; // PETSc options
};

int run_command(const RunArguments& args, int& argc, char**& argv);
int list_command(std::ostream& out);

} // namespace mpslab
