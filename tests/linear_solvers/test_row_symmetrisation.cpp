// RowSymmetrisation (diag(e) A symmetric) and the solver built on it, pcg_symmetrised_mic: known
// scalings, refusals, and agreement with the existing non-symmetric solver and a direct solve.
#include "linear_solvers/linear_solver.hpp"
#include "linear_solvers/row_symmetrisation.hpp"
#include "tests/linear_solvers/conformance.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace mpslab;
using namespace mpslab::test;

namespace {

SparseMatrix from_dense(const Eigen::MatrixXd& dense) {
  SparseMatrix A = dense.sparseView();
  A.makeCompressed();
  return A;
}

SparseMatrix row_scaled(const SparseMatrix& A, const std::vector<double>& e) {
  SparseMatrix S = A;
  for (int i = 0; i < S.outerSize(); ++i)
    for (SparseMatrix::InnerIterator it(S, i); it; ++it)
      it.valueRef() *= e[static_cast<std::size_t>(i)];
  return S;
}

// An EMPS-like row a_ij = -(L_j / L_i) k_ij with symmetric k, on a path 0 - 1 - 2 - 3 closed to a
// cycle by 3 - 0: e_i = L_i^2 up to a constant.
Eigen::MatrixXd size_weighted_cycle(const double (&L)[4]) {
  const double k[4][4] = {{0, 1.0, 0, 0.5}, {1.0, 0, 2.0, 0}, {0, 2.0, 0, 1.5}, {0.5, 0, 1.5, 0}};
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  for (int i = 0; i < 4; ++i) {
    double diagonal = 0.2; // a Dirichlet neighbour
    for (int j = 0; j < 4; ++j)
      if (k[i][j] != 0.0) {
        A(i, j) = -(L[j] / L[i]) * k[i][j];
        diagonal -= A(i, j);
      }
    A(i, i) = diagonal;
  }
  return A;
}

} // namespace

TEST_CASE("row symmetrisation finds e_i = L_i^2 for a size-weighted matrix", "[linear_solvers]") {
  const double L[4] = {1.0, 5.0, 2.0, 10.0};
  const SparseMatrix A = from_dense(size_weighted_cycle(L));
  REQUIRE(matrix_asymmetry(A) > 0.1);
  RowSymmetrisation symmetrisation;
  REQUIRE(symmetrisation.find(A));
  const auto& e = symmetrisation.scale();
  for (int i = 0; i < 4; ++i)
    CHECK(e[static_cast<std::size_t>(i)] == Approx(L[i] * L[i]).epsilon(1e-14));
  CHECK(symmetrisation.mismatch() <= 1e-15);
  CHECK(matrix_asymmetry(row_scaled(A, e)) <= 1e-15);
}

TEST_CASE("row symmetrisation of a symmetric matrix and of two components", "[linear_solvers]") {
  Eigen::MatrixXd dense(4, 4);
  dense << 2, -1, 0, 0, -3, 4, 0, 0, 0, 0, 1, 0, 0, 0, 0, 5; // {0, 1} coupled, 2 and 3 alone
  RowSymmetrisation symmetrisation;
  REQUIRE(symmetrisation.find(from_dense(dense)));
  const std::vector<double> expected{1.0, 1.0 / 3.0, 1.0, 1.0}; // e_1 = e_0 a_01 / a_10
  for (std::size_t i = 0; i < 4; ++i)
    CHECK(symmetrisation.scale()[i] == Approx(expected[i]).epsilon(1e-15));
  const auto classic = make_ppe_test_matrix(PpeKind::classic, 20, 16, 31);
  REQUIRE(symmetrisation.find(classic.A));
  for (double e : symmetrisation.scale())
    CHECK(e == 1.0);
}

TEST_CASE("row symmetrisation refuses what no row scaling makes symmetric", "[linear_solvers]") {
  RowSymmetrisation symmetrisation;
  const double L[4] = {1.0, 5.0, 2.0, 10.0};
  Eigen::MatrixXd cycle = size_weighted_cycle(L);
  cycle(3, 0) *= 1.01; // the products around the cycle 0-1-2-3 are no longer 1
  CHECK_FALSE(symmetrisation.find(from_dense(cycle)));
  Eigen::MatrixXd signs(2, 2);
  signs << 2, -1, 1, 2; // a_01 a_10 < 0
  CHECK_FALSE(symmetrisation.find(from_dense(signs)));
  Eigen::MatrixXd one_sided(2, 2);
  one_sided << 2, -1, 0, 1; // a Dirichlet row whose column is kept in row 0
  CHECK_FALSE(symmetrisation.find(from_dense(one_sided)));
  const auto emps = make_ppe_test_matrix(PpeKind::emps, 20, 16, 32, 0.1);
  CHECK_FALSE(symmetrisation.find(emps.A));
  const auto emps_no_dirichlet = make_ppe_test_matrix(PpeKind::emps, 20, 16, 32, 0.0);
  CHECK(symmetrisation.find(emps_no_dirichlet.A));

  LinearSolverSettings settings;
  settings.name = "pcg_symmetrised_mic";
  auto solver = make_linear_solver(settings);
  CHECK_THROWS_AS(solver->compute(emps.A, emps.symmetry), SolverRefusal);
  CHECK_NOTHROW(solver->compute(emps_no_dirichlet.A, emps_no_dirichlet.symmetry));
}

TEST_CASE("pcg_symmetrised_mic solves an EMPS-like system as BiCGSTAB-ILUT does",
          "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::emps, 48, 40, 33, 0.0);
  REQUIRE(system.symmetry == MatrixSymmetry::general);
  REQUIRE(matrix_asymmetry(system.A) > 0.05);
  const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), 34);
  const Eigen::VectorXd reference = direct_reference(system.A, b);
  LinearSolverSettings settings;
  settings.tolerance = 1e-10;
  settings.name = "pcg_symmetrised_mic";
  auto solver = make_linear_solver(settings);
  solver->compute(system.A, system.symmetry);
  CHECK(solver->describe().find("row-scaled") != std::string::npos);
  Eigen::VectorXd x;
  const SolveResult result = solver->solve(b, x);
  CHECK(result.converged);
  CHECK(relative_residual(system.A, b, x) <= 1e-10);
  // The solver measures the residual of diag(e) A x = diag(e) b and divides by e: at 1e-10 of
  // ||b|| the cancellation leaves about 1e-6 relative between the two (6e-7 on 1 thread, 2e-6 on
  // 2 threads, where the sums run in the sweep order).
  CHECK(result.relative_residual == Approx(relative_residual(system.A, b, x)).epsilon(1e-5));
  CHECK((x - reference).norm() / reference.norm() <= 1e-7);
  // CG on the symmetric form needs far fewer iterations than the unknowns.
  CHECK(result.iterations < system.A.rows() / 10);

  settings.name = "eigen_bicgstab_ilut";
  auto bicgstab = make_linear_solver(settings);
  bicgstab->compute(system.A, system.symmetry);
  Eigen::VectorXd y;
  REQUIRE(bicgstab->solve(b, y).converged);
  CHECK((x - y).norm() / y.norm() <= 1e-7);

  // Warm start from the converged solution: no iteration.
  const SolveResult again = solver->solve(b, x);
  CHECK(again.converged);
  CHECK(again.iterations == 0);
}

TEST_CASE("pcg_symmetrised_mic on a symmetric matrix is pcg_block_mic", "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 32, 35);
  const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), 36);
  LinearSolverSettings settings;
  settings.name = "pcg_block_mic";
  auto block = make_linear_solver(settings);
  settings.name = "pcg_symmetrised_mic";
  auto symmetrised = make_linear_solver(settings);
  block->compute(system.A, system.symmetry);
  symmetrised->compute(system.A, system.symmetry);
  Eigen::VectorXd x, y;
  const SolveResult first = block->solve(b, x);
  const SolveResult second = symmetrised->solve(b, y);
  CHECK(first.iterations == second.iterations);
  CHECK((x - y).norm() == 0.0);
}
