// The solver choice when the config is read (config_validation.hpp): solver.name against
// solver.method and solver.preconditioner, and PETSc options (a Krylov method or preconditioner
// for symmetric matrices only, on the general matrix of these policies, would be refused by PETSc
// at the first step).
#include "experiments/src/config_validation.hpp"
#include "experiments/src/step_settings.hpp"
#include "linear_solvers/linear_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace mpslab {

void resolve_solver_choice(SolverConfig& s, const std::function<int(const std::string&)>& source,
                           const ConfigFailure& fail) {
  const int by_name = source("solver.name");
  const int by_pair = std::max(source("solver.method"), source("solver.preconditioner"));
  if (by_pair > 0 && by_pair >= by_name) {
    std::string name;
    try {
      name = linear_solver_name(s.method, s.preconditioner);
    } catch (const std::invalid_argument& e) {
      fail(source("solver.preconditioner") >= source("solver.method") ? "solver.preconditioner"
                                                                      : "solver.method",
           e.what());
    }
    if (by_name == by_pair && name != s.name)
      fail("solver.name",
           fmt::format("expected the solver that solver.method = '{}' and solver.preconditioner "
                       "= '{}' name, '{}', or only one of the two ways; got '{}'",
                       s.method, s.preconditioner, name, s.name));
    s.name = name;
    return;
  }
  for (const auto& info : linear_solver_list())
    if (info.name == s.name) {
      s.method = info.method;
      s.preconditioner = info.preconditioner;
    }
}

std::string petsc_option_conflict(const RunConfig& c) {
  if (c.solver.name.rfind("petsc", 0) != 0)
    return "";
  // The PPE matrix is general when a symmetric-only solver would be refused for it.
  MpsSettings probe = mps_settings(c, 0.0);
  probe.solver.name = "eigen_cg_ic";
  const std::string key = policy_conflict(probe).key;
  if (key != "solver.name" && key != "policies.soil_boundary")
    return "";
  static const char* const symmetric_ksp[] = {"cg",     "pipecg",  "groppcg", "pipecgrr", "pipelcg",
                                              "fcg",    "pipefcg", "cr",      "pipecr",   "minres",
                                              "symmlq", "nash",    "stcg",    "gltr",     "qcg"};
  static const char* const symmetric_pc[] = {"icc", "cholesky"};
  const auto& o = c.solver.petsc_options;
  for (std::size_t k = 0; k + 1 < o.size(); ++k) {
    const auto& names =
        o[k] == "-ppe_ksp_type"
            ? std::vector<std::string>(std::begin(symmetric_ksp), std::end(symmetric_ksp))
        : o[k] == "-ppe_pc_type"
            ? std::vector<std::string>(std::begin(symmetric_pc), std::end(symmetric_pc))
            : std::vector<std::string>{};
    if (std::find(names.begin(), names.end(), o[k + 1]) != names.end())
      return fmt::format("{} {} needs a symmetric PPE matrix, and these policies assemble a "
                         "general one: use e.g. -ppe_ksp_type gmres or bcgs with -ppe_pc_type "
                         "ilu, gamg or hypre",
                         o[k], o[k + 1]);
  }
  return "";
}

} // namespace mpslab
