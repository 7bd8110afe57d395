// The level-set partition with a separator (level_set_partition.hpp) and the block-parallel DIC
// built on it (block_incomplete_cholesky.hpp): every row once, no coupling between two interiors,
// and the parallel preconditioner equal to the serial one of the permuted matrix; the permuted
// matrix the CG solves on several threads, and that solve on 1 to 3 threads (team_cg.hpp).
#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/level_set_partition.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>

using namespace mpslab;
using namespace mpslab::test;

namespace {

// part of each row in the partition: 0 .. parts-1 for the interiors, parts for the separator.
std::vector<int> part_of_rows(const RowPartition& partition) {
  std::vector<int> part(partition.rows.size(), partition.parts());
  for (int b = 0; b < partition.parts(); ++b)
    for (int at = partition.part_start[b]; at < partition.part_start[b + 1]; ++at)
      part[partition.rows[at]] = b;
  return part;
}

} // namespace

TEST_CASE("level-set partition: every row once, interiors never coupled", "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 3);
  const SparseMatrix& A = system.A;
  const int n = static_cast<int>(A.rows());
  const int parts = GENERATE(1, 2, 3, 4);
  RowPartition partition;
  partition_by_level_sets(A, parts, partition);
  REQUIRE(partition.parts() == parts);
  std::vector<int> sorted = partition.rows;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i)
    REQUIRE(sorted[i] == i);
  const auto part = part_of_rows(partition);
  for (int i = 0; i < n; ++i)
    for (SparseMatrix::InnerIterator it(A, i); it; ++it)
      if (part[i] < parts && part[it.col()] < parts)
        CHECK(part[i] == part[it.col()]);
  const int separator = n - partition.part_start[parts];
  if (parts == 1)
    CHECK(separator == 0);
  else
    CHECK(separator < n / 5); // a short cut through the mask, not a scattered split
  for (int b = 0; b <= parts; ++b) {
    const int hi = b < parts ? partition.part_start[b + 1] : n;
    for (int at = partition.part_start[b] + 1; at < hi; ++at)
      CHECK(partition.rows[at - 1] < partition.rows[at]);
  }
}

TEST_CASE("block DIC on 2 and 3 blocks is the serial DIC of the permuted matrix",
          "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 36, 28, 1);
  const SparseMatrix& A = system.A;
  const int n = static_cast<int>(A.rows());
  const int blocks = GENERATE(2, 3);
  BlockIncompleteCholesky parallel;
  parallel.factorise(A, blocks, 0.95);
  const auto& rows = parallel.partition().rows;
  // B = P A P^T with row at of B = row rows[at] of A.
  std::vector<int> position(static_cast<std::size_t>(n));
  for (int at = 0; at < n; ++at)
    position[rows[at]] = at;
  std::vector<Eigen::Triplet<double, int>> entries;
  for (int i = 0; i < n; ++i)
    for (SparseMatrix::InnerIterator it(A, i); it; ++it)
      entries.emplace_back(position[i], position[it.col()], it.value());
  SparseMatrix B(n, n);
  B.setFromTriplets(entries.begin(), entries.end());
  B.makeCompressed();
  BlockIncompleteCholesky serial;
  serial.factorise(B, 1, 0.95);

  const Eigen::VectorXd r = random_vector(n, 7);
  Eigen::VectorXd r_permuted(n), z(n), z_permuted(n);
  for (int at = 0; at < n; ++at)
    r_permuted[at] = r[rows[at]];
  const double rz = parallel.apply(r.data(), z.data());
  const double rz_serial = serial.apply(r_permuted.data(), z_permuted.data());
  CHECK(rz == Approx(rz_serial).epsilon(1e-12));
  for (int at = 0; at < n; ++at)
    CHECK(z[rows[at]] == Approx(z_permuted[at]).epsilon(1e-12).margin(1e-14));
}

TEST_CASE("permute_symmetrically gives P A P^T with each row split at its diagonal",
          "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::emps, 30, 24, 2);
  const SparseMatrix& A = system.A;
  const int n = static_cast<int>(A.rows());
  RowPartition partition;
  partition_by_level_sets(A, 3, partition);
  SparseMatrix B;
  permute_symmetrically(A, partition.rows, B);
  REQUIRE(B.nonZeros() == A.nonZeros());
  std::vector<int> position(static_cast<std::size_t>(n));
  for (int at = 0; at < n; ++at)
    position[partition.rows[at]] = at;
  const int* outer = B.outerIndexPtr();
  const int* inner = B.innerIndexPtr();
  // Each row: the columns before its own position, the diagonal, the columns after it.
  bool split = true;
  for (int at = 0; at < n; ++at) {
    int side = -1;
    for (int q = outer[at]; q < outer[at + 1]; ++q) {
      const int now = inner[q] < at ? -1 : (inner[q] == at ? 0 : 1);
      split = split && now >= side && !(now == 0 && side == 0);
      side = now;
    }
    split = split && side >= 0; // the diagonal is stored
  }
  CHECK(split);
  for (int i = 0; i < n; ++i) {
    REQUIRE(outer[position[i] + 1] - outer[position[i]] ==
            A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i]);
    for (SparseMatrix::InnerIterator it(A, i); it; ++it) {
      // B's rows are not sorted (coeff() would binary-search): look along the row.
      int q = outer[position[i]];
      while (q < outer[position[i] + 1] && inner[q] != position[it.col()])
        ++q;
      REQUIRE(q < outer[position[i] + 1]);
      CHECK(B.valuePtr()[q] == it.value());
    }
  }
}

TEST_CASE("pcg_block_mic and pcg_symmetrised_mic on 1 to 3 threads solve in the sweep order",
          "[linear_solvers]") {
  const auto kind = GENERATE(PpeKind::classic, PpeKind::emps);
  const auto system = make_ppe_test_matrix(kind, 40, 30, 5, 0.0);
  const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), 11);
  Eigen::SparseLU<SparseMatrix> lu(system.A);
  const Eigen::VectorXd exact = lu.solve(b);
  const int saved = omp_get_max_threads();
  std::vector<int> iterations;
  for (int threads = 1; threads <= 3; ++threads) {
    omp_set_num_threads(threads);
    LinearSolverSettings settings;
    settings.name = kind == PpeKind::classic ? "pcg_block_mic" : "pcg_symmetrised_mic";
    settings.tolerance = 1e-10;
    auto solver = make_linear_solver(settings);
    solver->compute(system.A, system.symmetry);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    const SolveResult result = solver->solve(b, x);
    INFO(settings.name << " on " << threads << " threads");
    CHECK(result.converged);
    CHECK((system.A * x - b).norm() <= 1e-10 * b.norm() * (1.0 + 1e-6));
    CHECK((x - exact).norm() <= 1e-6 * exact.norm());
    iterations.push_back(result.iterations);
    // a warm start from the solution needs no iteration (x is permuted in and out)
    const SolveResult again = solver->solve(b, x);
    CHECK(again.iterations == 0);
  }
  omp_set_num_threads(saved);
  // The separator costs iterations on this 5-point mask (about 1.6x on 2 threads), not a blow-up.
  CHECK(iterations[1] <= 2 * iterations[0]);
}
