// Registry of linear solvers: name -> factory. Each entry is also a Krylov method (or a direct
// solve) and a preconditioner, in the PETSc manner (KSP type and PC type): solver.method and
// solver.preconditioner choose an entry as solver.name does. One line per backend; the
// descriptions show in `mpslab list`. An unknown name is an error that lists the valid names.
#include "linear_solvers/backends.hpp"
#include "linear_solvers/linear_solver.hpp"

#include <array>
#include <stdexcept>

namespace mpslab {
namespace {

struct RegistryEntry {
  const char* name;
  const char* method;
  const char* preconditioner;
  const char* description;
  bool needs_symmetric;
  bool needs_symmetrisable; // a general matrix must be symmetric after a row scaling
  std::unique_ptr<LinearSolver> (*make)(const LinearSolverSettings&);
};

constexpr std::array registry{
    RegistryEntry{"eigen_cg_jacobi", "cg", "jacobi",
                  "Eigen conjugate gradients, Jacobi preconditioner", true, false,
                  make_eigen_cg_jacobi},
    RegistryEntry{"eigen_cg_ic", "cg", "ic", "Eigen conjugate gradients, incomplete Cholesky", true,
                  false, make_eigen_cg_ic},
    RegistryEntry{"eigen_bicgstab_jacobi", "bicgstab", "jacobi",
                  "Eigen BiCGSTAB, Jacobi preconditioner", false, false,
                  make_eigen_bicgstab_jacobi},
    RegistryEntry{"eigen_bicgstab_ilut", "bicgstab", "ilut",
                  "Eigen BiCGSTAB, incomplete LU with threshold (ILUT)", false, false,
                  make_eigen_bicgstab_ilut},
    RegistryEntry{"pcg_block_mic", "cg", "block_mic",
                  "mpslab conjugate gradients, block-parallel modified incomplete Cholesky", true,
                  false, make_pcg_block_mic},
    RegistryEntry{"pcg_symmetrised_mic", "cg", "symmetrised_block_mic",
                  "mpslab conjugate gradients on the row-scaled symmetric form diag(e) A (EMPS), "
                  "block-parallel modified incomplete Cholesky",
                  false, true, make_pcg_symmetrised_mic},
    RegistryEntry{"cholmod", "direct", "cholesky",
                  "SuiteSparse CHOLMOD supernodal Cholesky, direct", true, false, make_cholmod},
    RegistryEntry{"umfpack", "direct", "lu", "SuiteSparse UMFPACK multifrontal LU, direct", false,
                  false, make_umfpack},
    RegistryEntry{"petsc", "petsc", "petsc_options",
                  "PETSc KSP, MPI-distributed; method and PC from -ppe_ options", false, false,
                  make_petsc},
};

} // namespace

std::vector<LinearSolverInfo> linear_solver_list() {
  std::vector<LinearSolverInfo> list;
  for (const auto& entry : registry)
    list.push_back({entry.name, entry.description, entry.needs_symmetric, entry.needs_symmetrisable,
                    entry.method, entry.preconditioner});
  return list;
}

bool is_linear_solver(const std::string& name) {
  for (const auto& entry : registry)
    if (name == entry.name)
      return true;
  return false;
}

std::string linear_solver_name(const std::string& method, const std::string& preconditioner) {
  std::string methods, preconditioners;
  for (const auto& entry : registry) {
    if (method == entry.method && preconditioner == entry.preconditioner)
      return entry.name;
    if (methods.find(entry.method) == std::string::npos)
      methods += std::string(methods.empty() ? "" : ", ") + entry.method;
    if (method == entry.method)
      preconditioners += std::string(preconditioners.empty() ? "" : ", ") + entry.preconditioner;
  }
  if (preconditioners.empty())
    throw std::invalid_argument("unknown solver method '" + method +
                                "'; valid methods: " + methods);
  throw std::invalid_argument("no preconditioner '" + preconditioner + "' for method '" + method +
                              "'; valid for " + method + ": " + preconditioners);
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings) {
  if (!(settings.tolerance > 0.0))
    throw std::invalid_argument("linear solver tolerance must be > 0, got " +
                                std::to_string(settings.tolerance));
  if (settings.max_iterations < 1)
    throw std::invalid_argument("linear solver max_iterations must be >= 1, got " +
                                std::to_string(settings.max_iterations));
  for (const auto& entry : registry)
    if (settings.name == entry.name)
      return entry.make(settings);
  std::string valid;
  for (const auto& entry : registry)
    valid += std::string(valid.empty() ? "" : ", ") + entry.name;
  throw std::invalid_argument("unknown linear solver '" + settings.name +
                              "'; valid names: " + valid);
}

} // namespace mpslab
