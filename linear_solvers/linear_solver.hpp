// One small interface for every PPE solver backend (docs/architecture.md "Policies", PETSc KSP
// style).
//
//   compute(A, symmetry)  set-up (factorisation, preconditioner); refuses a matrix it cannot
//   handle;
//                         A must stay alive and unchanged until the last solve() after it (a
//                         backend may read it in place, as PETSc's KSPSetOperators does)
//   compute(A, symmetry, lattice_order)  the same, told an order of the rows that follows a
//                         spatial lattice (a grid's natural ordering); a backend whose
//                         preconditioner depends on the ordering may factorise in it, the others
//                         ignore it (the default)
//   solve(b, x)           x holds the initial guess on entry (warm start) and the solution on exit
//   describe()            what actually ran: method, preconditioner, tolerances (the -ksp_view
//   habit)
//
// Whether a matrix is symmetric is not read off its pattern: it follows from the operator policies
// (docs/method.md section 2) and travels with the matrix as MatrixSymmetry. matrix_asymmetry(A) =
// ||A - A^T||_F / ||A||_F is the numeric check for tests and debugging.
#pragma once

#include <Eigen/SparseCore>

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mpslab {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

enum class MatrixSymmetry { symmetric, general };

struct LinearSolverSettings {
  std::string name = "eigen_cg_ic";
  double tolerance = 1e-8; // relative residual ||b - Ax|| / ||b||
  int max_iterations = 10000;
  std::vector<std::string> petsc_options; // "-ppe_ksp_type gmres" style, prefix ppe_
};

struct SolveResult {
  int iterations = 0;
  double relative_residual = 0.0; // ||b - Ax|| / ||b|| measured after the solve
  bool converged = false;
};

// Thrown by compute() when a solver cannot handle the matrix (CG or CHOLMOD on a non-symmetric
// matrix).
class SolverRefusal : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class LinearSolver {
public:
  virtual ~LinearSolver() = default;
  virtual void compute(const SparseMatrix& A, MatrixSymmetry symmetry) = 0;
  // lattice_order: a permutation of the rows (empty: none).
  virtual void compute(const SparseMatrix& A, MatrixSymmetry symmetry,
                       std::span<const int> lattice_order) {
    static_cast<void>(lattice_order);
    compute(A, symmetry);
  }
  virtual SolveResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  virtual std::string name() const = 0;
  virtual std::string describe() const = 0;
};

struct LinearSolverInfo {
  std::string name;
  std::string description;
  bool needs_symmetric;
  // A general matrix is taken only if a positive row scaling makes it symmetric
  // (row_symmetrisation.hpp); others are refused.
  bool needs_symmetrisable = false;
  std::string method;         // Krylov method, or "direct" (the KSP type, in PETSc's terms)
  std::string preconditioner; // (the PC type)
};

// Every registered solver, in a stable order.
std::vector<LinearSolverInfo> linear_solver_list();
bool is_linear_solver(const std::string& name);
// The registered solver of this method and preconditioner; throws std::invalid_argument listing
// the valid methods, or the valid preconditioners of the method.
std::string linear_solver_name(const std::string& method, const std::string& preconditioner);
// Builds the solver named in settings; throws std::invalid_argument listing the valid names if
// unknown.
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings);

// ||A - A^T||_F / ||A||_F (0 for a zero matrix). O(nnz); for tests and the debug check.
double matrix_asymmetry(const SparseMatrix& A);

// ||b - A x||_2 / ||b||_2, with the convention 0 for b = 0 and x = 0 (and ||Ax|| otherwise).
double relative_residual(const SparseMatrix& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x);

// Sorts one CSR row by column (insertion sort: rows are short, and mostly sorted already).
inline void sort_row(int* column, double* value, int count) {
  for (int k = 1; k < count; ++k)
    for (int m = k; m > 0 && column[m - 1] > column[m]; --m) {
      std::swap(column[m - 1], column[m]);
      std::swap(value[m - 1], value[m]);
    }
}

} // namespace mpslab
