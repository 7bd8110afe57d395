// The row-range partition with a separator (row_range_partition.hpp): every row once, interiors
// never coupled and equal, and on a grid the separator is exactly the grid row after each cut;
// partition_for_sweeps keeps it for a coherent numbering and falls back to the level sets for a
// shuffled one; the block DIC reads a matrix in place only when its rows are split at the
// diagonal (block_incomplete_cholesky.hpp).
#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/row_range_partition.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <catch2/catch.hpp>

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

} // namespace

TEST_CASE("row-range partition: every row once and interiors never coupled and equal",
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
  for (int b = 1; b < parts; ++b) {
    const int size = partition.part_start[b + 1] - partition.part_start[b];
    CHECK(std::abs(size - partition.part_start[1]) <= separator / parts + 1);
  }
}

TEST_CASE("row-range partition of a grid: the separator is the grid row after each cut",
          "[linear_solvers]") {
  // The 5-point Laplacian of an nx x ny grid numbered row by row: with the cuts at c_b, the rows
  // c_b .. c_b + nx - 1 have their lower neighbour (i - nx) below the cut and nothing else does.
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
  // Equal interiors of (n - separator) / parts rows: part 0 has no separator rows, the later ones
  // nx each, so the cuts are at b interior + (b - 1) nx.
  const int interior = (n - nx * (parts - 1)) / parts;
  auto cut = [&](int b) { return b == 0 ? 0 : (b == parts ? n : b * interior + (b - 1) * nx); };
  std::vector<int> expected_interiors, expected_separator;
  for (int b = 0; b < parts; ++b) {
    const int from = b == 0 ? 0 : cut(b) + nx, to = cut(b + 1);
    for (int i = cut(b); i < from; ++i)
      expected_separator.push_back(i);
    for (int i = from; i < to; ++i)
      expected_interiors.push_back(i);
    CHECK(partition.part_start[b + 1] - partition.part_start[b] == to - from);
  }
  std::vector<int> expected = expected_interiors;
  expected.insert(expected.end(), expected_separator.begin(), expected_separator.end());
  CHECK(partition.rows == expected);
}

TEST_CASE(
    "partition_for_sweeps: row ranges for a coherent numbering and level sets for a shuffled one",
    "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 6);
  const int n = static_cast<int>(system.A.rows());
  RowPartition ranges;
  CHECK(partition_for_sweeps(system.A, 2, ranges));
  std::vector<int> position(static_cast<std::size_t>(n));
  std::iota(position.begin(), position.end(), 0);
  std::shuffle(position.begin(), position.end(), std::mt19937(11));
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
