// The row-range partition with a separator (row_range_partition.hpp): every row once, interiors
// never coupled and equal, and on a grid the separator is exactly the grid row after each cut;
// partition_for_sweeps keeps it for a coherent numbering and falls back to the level sets for a
// shuffled one; the block DIC reads a matrix in place only when its rows are split at the
// diagonal (block_incomplete_cholesky.hpp). In a given order the partition is that of the matrix
// renumbered in it, and pcg_block_mic told a lattice order on more than one thread solves exactly
// as on the matrix numbered in that order.
#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/row_range_partition.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace mpslab;
using namespace mpslab::test;

namespace {

// P A P^T for the permutation new row = position[old row].
SparseMatrix renumbered(const SparseMatrix& A, const std::vector<int>& position) {
  std::vector<Eigen::Triplet<double, int>> entries;
  for (int i = 0; i < A.outerSize(); ++i)
    for (SparseMatrix::InnerIterator it(A, i); it; ++it)
      entries.emplace_back(position[i], position[it.col()], it.value());
  SparseMatrix B(A.rows(), A.cols());
  B.setFromTriplets(entries.begin(), entries.end());
  B.makeCompressed();
  return B;
}

// A random permutation of 0 .. n - 1 (new row = position[old row]).
std::vector<int> shuffled_positions(int n, unsigned seed) {
  std::vector<int> position(static_cast<std::size_t>(n));
  std::iota(position.begin(), position.end(), 0);
  std::shuffle(position.begin(), position.end(), std::mt19937(seed));
  return position;
}

} // namespace

TEST_CASE("row-range partition: every row once and interiors never coupled and of equal loads",
          "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 5);
  const SparseMatrix& A = system.A;
  const int n = static_cast<int>(A.rows());
  const int parts = GENERATE(1, 2, 3, 4);
  RowPartition partition;
  const int separator = partition_by_row_ranges(A, parts, partition);
  REQUIRE(partition.parts() == parts);
  REQUIRE(separator == n - partition.part_start[parts]);
  std::vector<int> sorted = partition.rows;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i)
    REQUIRE(sorted[i] == i);
  // Each part is a range of rows: its first row, from the interior and separator rows it holds.
  std::vector<int> part(static_cast<std::size_t>(n), parts);
  for (int b = 0; b < parts; ++b)
    for (int at = partition.part_start[b]; at < partition.part_start[b + 1]; ++at)
      part[partition.rows[at]] = b;
  for (int b = 0; b <= parts; ++b) {
    const int hi = b < parts ? partition.part_start[b + 1] : n;
    for (int at = partition.part_start[b] + 1; at < hi; ++at)
      CHECK(partition.rows[at - 1] < partition.rows[at]); // row order within each group
  }
  for (int i = 0; i < n; ++i)
    for (SparseMatrix::InnerIterator it(A, i); it; ++it)
      if (part[i] < parts && part[it.col()] < parts)
        CHECK(part[i] == part[it.col()]);
  if (parts == 1)
    CHECK(separator == 0);
  else
    CHECK(separator < n / 8); // about one grid row per cut of the 40-wide mask
  // Equal loads in entries, each within one row's of its share (so two within two rows'): each
  // interior, with the separator added to part 0's (its thread sweeps it).
  auto entries = [&](int i) { return A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i]; };
  int widest = 0;
  for (int i = 0; i < n; ++i)
    widest = std::max(widest, entries(i));
  std::vector<int> load(static_cast<std::size_t>(parts), 0);
  for (int b = 0; b < parts; ++b)
    for (int at = partition.part_start[b]; at < partition.part_start[b + 1]; ++at)
      load[b] += entries(partition.rows[at]);
  for (int at = partition.part_start[parts]; at < n; ++at)
    load[0] += entries(partition.rows[at]);
  for (int b = 1; b < parts; ++b) {
    INFO("part " << b << " of " << parts << ", separator " << separator);
    CHECK(std::abs(load[b] - load[0]) <= 2 * widest);
  }
}

TEST_CASE("row-range partition of a grid: the separator is the grid row after each cut",
          "[linear_solvers]") {
  // The 5-point Laplacian of an nx x ny grid numbered row by row: with the cuts at c_b, the rows
  // c_b .. c_b + nx - 1 have their lower neighbour (i - nx) below the cut and nothing else does;
  // the cuts make the loads equal in entries (the first part's thread takes the separator).
  const int nx = 7, ny = 12, n = nx * ny, parts = GENERATE(2, 3);
  std::vector<Eigen::Triplet<double, int>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 4.0);
    for (int k : {i - nx, i + nx})
      if (k >= 0 && k < n)
        entries.emplace_back(i, k, -1.0);
    if (i % nx > 0)
      entries.emplace_back(i, i - 1, -1.0);
    if (i % nx < nx - 1)
      entries.emplace_back(i, i + 1, -1.0);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  RowPartition partition;
  REQUIRE(partition_by_row_ranges(A, parts, partition) == nx * (parts - 1));
  // Part b > 0 starts at its cut c_b, its first separator row; its separator is exactly the nx
  // rows c_b .. c_b + nx - 1, and the interiors are the ranges between, in row order.
  const int interiors = partition.part_start[parts];
  std::vector<int> cut(static_cast<std::size_t>(parts) + 1, n);
  cut[0] = 0;
  for (int b = 1; b < parts; ++b)
    cut[b] = partition.rows[interiors + (b - 1) * nx];
  std::vector<int> expected_interiors, expected_separator;
  std::vector<int> interior_entries;
  for (int b = 0; b < parts; ++b) {
    const int from = b == 0 ? 0 : cut[b] + nx, to = cut[b + 1];
    for (int i = cut[b]; i < from; ++i)
      expected_separator.push_back(i);
    int held = 0;
    for (int i = from; i < to; ++i) {
      expected_interiors.push_back(i);
      held += A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i];
    }
    CHECK(partition.part_start[b + 1] - partition.part_start[b] == to - from);
    interior_entries.push_back(held);
  }
  std::vector<int> expected = expected_interiors;
  expected.insert(expected.end(), expected_separator.begin(), expected_separator.end());
  CHECK(partition.rows == expected);
  // The loads are equal, each within one row's entries (at most 5) of its share: each interior,
  // with the separator (full grid rows of 5 entries, 4 at the two ends) added to the first; so
  // the first interior has fewer rows than the second.
  const int separator_entries = (parts - 1) * (5 * nx - 2);
  INFO("interior rows " << partition.part_start[1] << ", "
                        << partition.part_start[2] - partition.part_start[1]);
  for (int b = 1; b < parts; ++b)
    CHECK(std::abs(interior_entries[b] - (interior_entries[0] + separator_entries)) <= 10);
  CHECK(partition.part_start[1] < partition.part_start[2] - partition.part_start[1]);
}

TEST_CASE(
    "partition_for_sweeps: row ranges for a coherent numbering and level sets for a shuffled one",
    "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 6);
  const int n = static_cast<int>(system.A.rows());
  RowPartition ranges;
  CHECK(partition_for_sweeps(system.A, 2, ranges));
  const std::vector<int> position = shuffled_positions(n, 11);
  const SparseMatrix shuffled = renumbered(system.A, position);
  RowPartition fallback, level_sets;
  CHECK(partition_by_row_ranges(shuffled, 2, fallback) > n / 4);
  CHECK_FALSE(partition_for_sweeps(shuffled, 2, fallback));
  partition_by_level_sets(shuffled, 2, level_sets);
  CHECK(fallback.rows == level_sets.rows);
  CHECK(fallback.part_start == level_sets.part_start);
}

TEST_CASE("block DIC: a row not split at its diagonal sends the matrix to the copy",
          "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 30, 20, 8);
  const SparseMatrix& A = system.A; // sorted rows: read in place
  const int n = static_cast<int>(A.rows());
  // The same matrix with every row's entries in reverse order (columns decreasing).
  SparseMatrix reversed = A;
  for (int i = 0; i < n; ++i) {
    const int lo = reversed.outerIndexPtr()[i], hi = reversed.outerIndexPtr()[i + 1];
    std::reverse(reversed.innerIndexPtr() + lo, reversed.innerIndexPtr() + hi);
    std::reverse(reversed.valuePtr() + lo, reversed.valuePtr() + hi);
  }
  BlockIncompleteCholesky in_place, copied;
  in_place.factorise(A, 1, 0.95);
  copied.factorise(reversed, 1, 0.95);
  const Eigen::VectorXd r = random_vector(n, 9);
  Eigen::VectorXd z(n), z_copied(n);
  const double rz = in_place.apply(r.data(), z.data());
  // The copy sorts each row into the sweep order: the same arithmetic in the same order.
  CHECK(copied.apply(r.data(), z_copied.data()) == rz);
  CHECK(z == z_copied);
  CHECK(rz > 0.0); // M is positive definite
}

TEST_CASE("row-range partition in a given order: the ranges of the order, mapped to its rows",
          "[linear_solvers]") {
  // Shuffled = P A P^T; in the order that lists the shuffled rows of A's rows 0, 1, ..., the
  // partition is A's own, row for row.
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 5);
  const int n = static_cast<int>(system.A.rows());
  const std::vector<int> position = shuffled_positions(n, 3);
  const SparseMatrix shuffled = renumbered(system.A, position);
  const int parts = GENERATE(1, 2, 3);
  RowPartition own, ordered;
  const int separator = partition_by_row_ranges(system.A, parts, own);
  CHECK(partition_by_row_ranges(shuffled, parts, ordered, position) == separator);
  CHECK(ordered.part_start == own.part_start);
  REQUIRE(ordered.rows.size() == own.rows.size());
  for (std::size_t at = 0; at < own.rows.size(); ++at)
    CHECK(ordered.rows[at] == position[own.rows[at]]);
  // An order that is not a permutation of the rows is refused.
  std::vector<int> twice = position;
  twice[1] = twice[0];
  CHECK_THROWS_AS(partition_by_row_ranges(shuffled, 2, ordered, twice), std::invalid_argument);
  CHECK_THROWS_AS(
      partition_by_row_ranges(shuffled, 2, ordered, std::span<const int>(twice).first(5)),
      std::invalid_argument);
}

TEST_CASE("pcg_block_mic told a lattice order solves as on the matrix numbered in it",
          "[linear_solvers]") {
  // A shuffled numbering of the grid, told the grid's own order: on 2 threads the partition, the
  // permuted matrix and the factor are those of the grid numbering (up to the order of the entries
  // within a row, i.e. round-off), so are the iterations, fewer than the level sets' that a
  // shuffled numbering falls back to; one thread solves the shuffled matrix in its own order and
  // ignores the hint.
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 5);
  const int n = static_cast<int>(system.A.rows());
  const std::vector<int> position = shuffled_positions(n, 5);
  const SparseMatrix shuffled = renumbered(system.A, position);
  const Eigen::VectorXd b = random_vector(n, 7);
  Eigen::VectorXd shuffled_b(n);
  for (int i = 0; i < n; ++i)
    shuffled_b[position[i]] = b[i];
  const int saved = omp_get_max_threads();
  const int threads = GENERATE(1, 2);
  omp_set_num_threads(threads);
  LinearSolverSettings settings;
  settings.name = "pcg_block_mic";
  settings.tolerance = 1e-10;
  auto solve = [&](const SparseMatrix& A, const Eigen::VectorXd& rhs, std::span<const int> order,
                   Eigen::VectorXd& x) {
    auto solver = make_linear_solver(settings);
    solver->compute(A, MatrixSymmetry::symmetric, order);
    x = Eigen::VectorXd::Zero(n);
    return solver->solve(rhs, x);
  };
  Eigen::VectorXd own, hinted, plain;
  const SolveResult in_grid = solve(system.A, b, {}, own);
  const SolveResult told = solve(shuffled, shuffled_b, position, hinted);
  const SolveResult not_told = solve(shuffled, shuffled_b, {}, plain);
  omp_set_num_threads(saved);
  INFO(threads << " threads: " << in_grid.iterations << " iterations in the grid order, "
               << told.iterations << " told it, " << not_told.iterations << " not told");
  REQUIRE(told.converged);
  REQUIRE(not_told.converged);
  if (threads == 1) {
    CHECK(told.iterations == not_told.iterations);
    CHECK(hinted == plain);
  } else {
    CHECK(told.iterations == in_grid.iterations);
    CHECK(told.iterations < not_told.iterations); // 16 against 31
    for (int i = 0; i < n; ++i)
      REQUIRE(hinted[position[i]] == Approx(own[i]).epsilon(1e-12));
  }
}
