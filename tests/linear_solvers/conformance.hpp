// The conformance check every registered solver runs (Eigen's check_sparse_spd_solving habit): a
// solver either refuses the matrix with SolverRefusal (and only if it must), or reaches the
// tolerance on the true residual and matches a direct solve (SparseLU) within the rigorous bound
// ||x - x*|| / ||x*|| <= kappa_2(A) ||b - Ax|| / ||b||.
#pragma once

#include "linear_solvers/linear_solver.hpp"
#include "linear_solvers/row_symmetrisation.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>

#include <string>

namespace mpslab::test {

inline Eigen::VectorXd direct_reference(const SparseMatrix& A, const Eigen::VectorXd& b) {
  const Eigen::SparseMatrix<double> column_major = A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(column_major);
  REQUIRE(lu.info() == Eigen::Success);
  return lu.solve(b);
}

// 2-norm condition number: a dense SVD for N <= 1500; above, power iteration on A^T A for sigma_max
// and inverse power iteration (LU solves) for sigma_min, 300 steps each. The iterative values
// approach sigma_max and 1/sigma_min from below, so the estimate is a lower bound of kappa_2 and
// the check using it is, if anything, stricter.
inline double condition_number(const SparseMatrix& A) {
  if (A.rows() <= 1500) {
    const Eigen::MatrixXd dense = A;
    const Eigen::BDCSVD<Eigen::MatrixXd> svd(dense);
    const auto& s = svd.singularValues();
    return s[0] / s[s.size() - 1];
  }
  const Eigen::SparseMatrix<double> column_major = A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(column_major);
  REQUIRE(lu.info() == Eigen::Success);
  Eigen::VectorXd v = Eigen::VectorXd::Ones(A.rows()).normalized();
  double sigma_max = 0.0, inverse_sigma_min = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd w = A.transpose() * (A * v);
    sigma_max = std::sqrt(w.norm());
    v = w.normalized();
  }
  v = Eigen::VectorXd::Ones(A.rows()).normalized();
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd y = lu.solve(v);             // A^{-1} v
    const Eigen::VectorXd w = lu.transpose().solve(y); // A^{-T} A^{-1} v
    inverse_sigma_min = std::sqrt(w.norm());
    v = w.normalized();
  }
  return sigma_max * inverse_sigma_min;
}

// A symmetric-only solver refuses every general matrix; a row-symmetrising one
// (pcg_symmetrised_mic) the general matrices with no positive row scaling to a symmetric one (here:
// a Dirichlet row that keeps its column in the other rows, an entry without its transposed
// partner).
inline bool solver_must_refuse(const std::string& name, MatrixSymmetry symmetry,
                               const SparseMatrix& A) {
  if (symmetry == MatrixSymmetry::symmetric)
    return false;
  for (const auto& info : linear_solver_list())
    if (info.name == name)
      return info.needs_symmetric || (info.needs_symmetrisable && !RowSymmetrisation().find(A));
  return false;
}

inline void check_conformance(const LinearSolverSettings& settings, const SparseMatrix& A,
                              MatrixSymmetry symmetry, const Eigen::VectorXd& b, double kappa,
                              bool must_refuse);

inline void check_conformance(const LinearSolverSettings& settings, const SparseMatrix& A,
                              MatrixSymmetry symmetry, const Eigen::VectorXd& b, double kappa) {
  check_conformance(settings, A, symmetry, b, kappa,
                    solver_must_refuse(settings.name, symmetry, A));
}

inline void check_conformance(const LinearSolverSettings& settings, const SparseMatrix& A,
                              MatrixSymmetry symmetry, const Eigen::VectorXd& b, double kappa,
                              bool must_refuse) {
  INFO("solver " << settings.name << ", N = " << A.rows() << ", tolerance " << settings.tolerance);
  auto solver = make_linear_solver(settings);
  REQUIRE(solver->name() == settings.name);
  if (must_refuse) {
    REQUIRE_THROWS_AS(solver->compute(A, symmetry), SolverRefusal);
    return;
  }
  REQUIRE_NOTHROW(solver->compute(A, symmetry));
  INFO(solver->describe());
  Eigen::VectorXd x;
  const SolveResult result = solver->solve(b, x);
  REQUIRE(x.size() == b.size());
  CHECK(result.converged);
  CHECK(result.relative_residual <= settings.tolerance);
  const double true_residual = relative_residual(A, b, x);
  CHECK(true_residual <= settings.tolerance);
  CHECK(result.relative_residual == Approx(true_residual).epsilon(1e-6).margin(1e-15));
  const Eigen::VectorXd reference = direct_reference(A, b);
  const double error = (x - reference).norm() / reference.norm();
  CHECK(error <= kappa * true_residual + 1e-14);
}

} // namespace mpslab::test
