// Registry of linear solvers: name -> factory (PETSc KSP style). One line per backend; the
// descriptions show in `mpslab list`. An unknown name is an error that lists the valid names.
#include "linear_solvers/backends.hpp"
#include "linear_solvers/linear_solver.hpp"

#include <array>
#include <stdexcept>

namespace mpslab {
namespace {

struct RegistryEntry {
  const char* name;
  const char* description;
  bool needs_symmetric;
  bool needs_symmetrisable; // a general matrix must be symmetric after a row scaling
  std::unique_ptr<LinearSolver> (*make)(const LinearSolverSettings&);
};

constexpr std::array registry{
    RegistryEntry{"eigen_cg_jacobi", "Eigen conjugate gradients, Jacobi preconditioner", true,
                  false, make_eigen_cg_jacobi},
    RegistryEntry{"eigen_cg_ic", "Eigen conjugate gradients, incomplete Cholesky", true, false,
                  make_eigen_cg_ic},
    RegistryEntry{"eigen_bicgstab_jacobi", "Eigen BiCGSTAB, Jacobi preconditioner", false, false,
                  make_eigen_bicgstab_jacobi},
    RegistryEntry{"eigen_bicgstab_ilut", "Eigen BiCGSTAB, incomplete LU with threshold (ILUT)",
                  false, false, make_eigen_bicgstab_ilut},
    RegistryEntry{"pcg_block_mic",
                  "mpslab conjugate gradients, block-parallel modified incomplete Cholesky", true,
                  false, make_pcg_block_mic},
    RegistryEntry{"pcg_symmetrised_mic",
                  "mpslab conjugate gradients on the row-scaled symmetric form diag(e) A (EMPS), "
                  "block-parallel modified incomplete Cholesky",
                  false, true, make_pcg_symmetrised_mic},
    RegistryEntry{"cholmod", "SuiteSparse CHOLMOD supernodal Cholesky, direct", true, false,
                  make_cholmod},
    RegistryEntry{"umfpack", "SuiteSparse UMFPACK multifrontal LU, direct", false, false,
                  make_umfpack},
    RegistryEntry{"petsc", "PETSc KSP, MPI-distributed; method and PC from -ppe_ options", false,
                  false, make_petsc},
};

} // namespace

std::vector<LinearSolverInfo> linear_solver_list() {
  std::vector<LinearSolverInfo> list;
  for (const auto& entry : registry)
    list.push_back(
        {entry.name, entry.description, entry.needs_symmetric, entry.needs_symmetrisable});
  return list;
}

bool is_linear_solver(const std::string& name) {
  for (const auto& entry : registry)
    if (name == entry.name)
      return true;
  return false;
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
