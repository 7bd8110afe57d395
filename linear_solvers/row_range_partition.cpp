// Row-range partition with a separator: see row_range_partition.hpp for the method.
#include "linear_solvers/row_range_partition.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpslab {
namespace {

constexpr int max_passes = 4; // of the interiors' cuts

} // namespace

int partition_by_row_ranges(const SparseMatrix& A, int parts, RowPartition& partition,
                            std::span<const int> order) {
  const int n = static_cast<int>(A.rows());
  parts = clamp_parts(n, parts, partition);
  if (!order.empty() && static_cast<int>(order.size()) != n)
    throw std::invalid_argument("partition_by_row_ranges: an order of " +
                                std::to_string(order.size()) + " rows for a matrix of " +
                                std::to_string(n));
  if (parts == 1) {
    if (!order.empty())
      partition.rows.assign(order.begin(), order.end());
    return 0;
  }
  // The position of each row in the order (i itself without one).
  std::vector<int> position;
  if (!order.empty()) {
    position.assign(static_cast<std::size_t>(n), -1);
    for (int at = 0; at < n; ++at)
      if (order[at] < 0 || order[at] >= n || position[order[at]] >= 0)
        throw std::invalid_argument(
            "partition_by_row_ranges: the order is not a permutation (row " +
            std::to_string(order[at]) + " at position " + std::to_string(at) + ")");
      else
        position[order[at]] = at;
  }
  // lowest_at, the smallest position of a column of the row at position at (at itself when it has
  // no entry before it), and the row's entries, entries_at (the work of its product and sweeps).
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const int* count = A.isCompressed() ? nullptr : A.innerNonZeroPtr();
  const int* place = position.empty() ? nullptr : position.data();
  std::vector<int> lowest(static_cast<std::size_t>(n)), entries(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (int at = 0; at < n; ++at) {
    const int i = place ? order[at] : at;
    const int end = count ? outer[i] + count[i] : outer[i + 1];
    int low = at;
    for (int p = outer[i]; p < end; ++p)
      low = std::min(low, place ? place[column[p]] : column[p]);
    lowest[at] = low;
    entries[at] = end - outer[i];
  }
  // The cuts: first ranges of equal entries.
  std::vector<std::int64_t> cut(static_cast<std::size_t>(parts) + 1, n);
  std::vector<int> separator_of(static_cast<std::size_t>(parts), 0);
  std::int64_t total = 0;
  for (int at = 0; at < n; ++at)
    total += entries[at];
  cut[0] = 0;
  std::int64_t before = 0; // the entries of rows 0 .. at - 1
  for (int at = 0, b = 1; at < n && b < parts; before += entries[at++])
    while (b < parts && before * parts >= total * b)
      cut[b++] = at;
  // Then the interiors' cuts for the separator of the cuts before, until that separator's
  // entries repeat (the last part takes what the others leave, which the separator's change
  // would otherwise unbalance); at most a few passes of O(n).
  int separator = 0;
  std::int64_t separator_entries = -1;
  for (int pass = 0;; ++pass) {
    separator = 0;
    std::int64_t now = 0;
    for (int b = 0; b < parts; ++b) {
      separator_of[b] = 0;
      for (std::int64_t at = cut[b]; at < cut[b + 1]; ++at)
        if (lowest[at] < cut[b]) {
          ++separator_of[b];
          now += entries[at];
        }
      separator += separator_of[b];
    }
    if (now == separator_entries || pass == max_passes)
      break;
    separator_entries = now;
    // Each thread's load is total / parts entries: part 0's interior and the separator (its
    // thread sweeps the separator and owns its rows in the CG, team_cg.hpp), each other part's
    // interior; the cuts follow the running sum, so that no cut's overshoot (less than one row)
    // adds up.
    std::int64_t held = 0; // the interiors' entries before the cut
    for (int b = 0; b + 1 < parts; ++b) {
      const std::int64_t target = total * (b + 1) / parts - separator_entries;
      std::int64_t at = cut[b];
      for (; at < n && held < target; ++at)
        held += lowest[at] >= cut[b] ? entries[at] : 0;
      cut[b + 1] = at;
    }
  }
  // The interiors in row order, then the separator in row order.
  partition.part_start.assign(static_cast<std::size_t>(parts) + 1, 0);
  for (int b = 0; b < parts; ++b)
    partition.part_start[b + 1] =
        partition.part_start[b] + static_cast<int>(cut[b + 1] - cut[b]) - separator_of[b];
  int interior_at = 0, separator_at = partition.part_start[parts];
  for (int b = 0; b < parts; ++b)
    for (std::int64_t at = cut[b]; at < cut[b + 1]; ++at)
      partition.rows[lowest[at] < cut[b] ? separator_at++ : interior_at++] =
          place ? order[at] : static_cast<int>(at);
  return separator;
}

bool partition_for_sweeps(const SparseMatrix& A, int parts, RowPartition& partition,
                          double max_separator_share, std::span<const int> order) {
  const int separator = partition_by_row_ranges(A, parts, partition, order);
  if (separator <= max_separator_share * static_cast<double>(A.rows()))
    return true;
  partition_by_level_sets(A, parts, partition);
  return false;
}

} // namespace mpslab
