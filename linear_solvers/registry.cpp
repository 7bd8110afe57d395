// Registry of linear solvers: name -> factory (PETSc KSP style). Backends register below.
#include "linear_solvers/linear_solver.hpp"

namespace mpslab {

std::vector<LinearSolverInfo> linear_solver_list() { return {}; }

bool is_linear_solver(const std::string& name) {
  for (const auto& info : linear_solver_list())
    if (info.name == name) return true;
  return false;
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings) {
  throw std::invalid_argument("unknown linear solver '" + settings.name + "'");
}

} // namespace mpslab
