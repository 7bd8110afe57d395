// The names a config may give for each policy axis and for the linear solver, with one-line
// descriptions
// (`mpslab list`). Operator axes come from the operators' variants, step axes from the MPS step's,
// solvers from the solver registry: nothing is listed here that cannot run.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mpslab {

struct PolicyEntry {
  std::string name;
  std::string description;
  // "beta = 0.97 (> 0 and <= 1): surface when n_i < beta n0_i", one per declared parameter.
  std::vector<std::string> parameters = {};
};

struct CatalogueAxis {
  std::string axis;
  std::vector<PolicyEntry> entries;
};

std::vector<CatalogueAxis> policy_catalogue();
std::vector<std::string> policy_names(std::string_view axis);
// The solver registry's methods and preconditioners (solver.method, solver.preconditioner), each
// once, in registry order.
std::vector<std::string> solver_methods();
std::vector<std::string> solver_preconditioners();

} // namespace mpslab
