// Shared pieces of the backends (internal to linear_solvers/): argument checks, the b = 0 shortcut,
// and the restart loop that makes every Eigen iterative solver answer to the *true* relative
// residual.
//
// Eigen's CG and BiCGSTAB stop on the recursively updated residual ||r_k|| / ||b||, which drifts
// from the true one
// ||b - A x_k|| / ||b|| in floating point (Greenbaum 1997, ch. 7). After each run the true residual
// is measured; if it misses the tolerance the method restarts from the current iterate (a fresh
// residual), at most max_true_residual_restarts times and never past max_iterations in total.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace mpslab::detail {

inline constexpr int max_true_residual_restarts = 3;

inline void require_square(const SparseMatrix& A, const std::string& solver) {
  if (A.rows() != A.cols())
    throw std::invalid_argument(solver + ": matrix must be square, got " +
                                std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
}

inline void require_symmetric(MatrixSymmetry symmetry, const std::string& solver,
                              const std::string& why) {
  if (symmetry != MatrixSymmetry::symmetric)
    throw SolverRefusal(
        solver + " refuses a matrix declared general (non-symmetric, e.g. an EMPS PPE): " + why +
        "; use eigen_bicgstab_ilut, umfpack or petsc with a non-symmetric KSP");
}

inline void require_computed(bool computed, Eigen::Index rows, const Eigen::VectorXd& b,
                             const std::string& solver) {
  if (!computed)
    throw std::logic_error(solver + ": solve() called before compute()");
  if (b.size() != rows)
    throw std::invalid_argument(solver + ": right-hand side has " + std::to_string(b.size()) +
                                " entries, matrix has " + std::to_string(rows) + " rows");
}

// x keeps a guess of the right size; anything else starts from zero.
inline void prepare_guess(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (x.size() != b.size() || !x.allFinite())
    x = Eigen::VectorXd::Zero(b.size());
}

// b = 0 has the solution x = 0 exactly; no solver is run (and nothing is divided by ||b||).
inline bool solve_zero_rhs(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveResult& result) {
  if (b.squaredNorm() != 0.0)
    return false;
  x = Eigen::VectorXd::Zero(b.size());
  result = SolveResult{0, 0.0, true};
  return true;
}

// Runs an Eigen iterative solver (already computed on A) to the true relative residual `tolerance`.
template <class EigenIterativeSolver>
SolveResult solve_to_true_residual(EigenIterativeSolver& solver, const SparseMatrix& A,
                                   const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                                   int max_iterations) {
  SolveResult result;
  if (solve_zero_rhs(b, x, result))
    return result;
  prepare_guess(b, x);
  const double b_norm = b.norm();
  result.relative_residual = (b - A * x).norm() / b_norm;
  for (int run = 0; run <= max_true_residual_restarts; ++run) {
    if (result.relative_residual <= tolerance)
      break;
    const int budget = max_iterations - result.iterations;
    if (budget <= 0)
      break;
    solver.setMaxIterations(budget);
    const Eigen::VectorXd guess = x;
    x = solver.solveWithGuess(b, guess);
    result.iterations += static_cast<int>(solver.iterations());
    result.relative_residual = (b - A * x).norm() / b_norm;
    if (!std::isfinite(result.relative_residual) || solver.info() == Eigen::NumericalIssue)
      break;
    if (solver.iterations() == 0)
      break; // the recursive residual already meets the tolerance: no progress
  }
  result.converged =
      std::isfinite(result.relative_residual) && result.relative_residual <= tolerance;
  return result;
}

// A direct factorisation answers to the same true relative residual: after the solve, up to
// max_refinement_steps steps of iterative refinement x += F^{-1}(b - Ax) (Wilkinson 1963; Higham
// 2002, ch. 12) while the tolerance is missed. iterations counts the solves with the factors (1 +
// refinement steps).
inline constexpr int max_refinement_steps = 2;

template <class Factorisation>
SolveResult solve_direct_to_true_residual(Factorisation& factors, const SparseMatrix& A,
                                          const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                          double tolerance) {
  SolveResult result;
  if (solve_zero_rhs(b, x, result))
    return result;
  const double b_norm = b.norm();
  x = factors.solve(b);
  result.iterations = 1;
  Eigen::VectorXd r = b - A * x;
  result.relative_residual = r.norm() / b_norm;
  for (int step = 0; step < max_refinement_steps && std::isfinite(result.relative_residual) &&
                     result.relative_residual > tolerance;
       ++step) {
    const Eigen::VectorXd correction = factors.solve(r);
    x += correction;
    ++result.iterations;
    r = b - A * x;
    result.relative_residual = r.norm() / b_norm;
  }
  result.converged =
      std::isfinite(result.relative_residual) && result.relative_residual <= tolerance;
  return result;
}

inline std::string format_double(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

} // namespace mpslab::detail
