// Row-range partition with a separator: see row_range_partition.hpp for the method.
#include "linear_solvers/row_range_partition.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mpslab {

int partition_by_row_ranges(const SparseMatrix& A, int parts, RowPartition& partition) {
  const int n = static_cast<int>(A.rows());
  parts = clamp_parts(n, parts, partition);
  if (parts == 1)
    return 0;
  // lowest_i, the smallest column of row i (the row itself when it has no entry below it).
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const int* count = A.isCompressed() ? nullptr : A.innerNonZeroPtr();
  std::vector<int> lowest(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const int end = count ? outer[i] + count[i] : outer[i + 1];
    int low = i;
    for (int p = outer[i]; p < end; ++p)
      low = std::min(low, column[p]);
    lowest[i] = low;
  }
  // The cuts, twice: equal ranges, then ranges with equal interiors.
  std::vector<std::int64_t> cut(static_cast<std::size_t>(parts) + 1);
  std::vector<int> separator_of(static_cast<std::size_t>(parts), 0);
  for (int b = 0; b <= parts; ++b)
    cut[b] = static_cast<std::int64_t>(n) * b / parts;
  int separator = 0;
  for (int pass = 0; pass < 2; ++pass) {
    separator = 0;
    for (int b = 0; b < parts; ++b) {
      separator_of[b] = 0;
      for (std::int64_t i = cut[b]; i < cut[b + 1]; ++i)
        separator_of[b] += lowest[i] < cut[b];
      separator += separator_of[b];
    }
    if (pass == 1)
      break;
    const std::int64_t interior = (n - separator) / parts;
    for (int b = 0; b + 1 < parts; ++b)
      cut[b + 1] = std::min<std::int64_t>(n, cut[b] + interior + separator_of[b]);
  }
  // The interiors in row order, then the separator in row order.
  partition.part_start.assign(static_cast<std::size_t>(parts) + 1, 0);
  for (int b = 0; b < parts; ++b)
    partition.part_start[b + 1] =
        partition.part_start[b] + static_cast<int>(cut[b + 1] - cut[b]) - separator_of[b];
  int interior_at = 0, separator_at = partition.part_start[parts];
  for (int b = 0; b < parts; ++b)
    for (std::int64_t i = cut[b]; i < cut[b + 1]; ++i)
      partition.rows[lowest[i] < cut[b] ? separator_at++ : interior_at++] = static_cast<int>(i);
  return separator;
}

bool partition_for_sweeps(const SparseMatrix& A, int parts, RowPartition& partition,
                          double max_separator_share) {
  const int separator = partition_by_row_ranges(A, parts, partition);
  if (separator <= max_separator_share * static_cast<double>(A.rows()))
    return true;
  partition_by_level_sets(A, parts, partition);
  return false;
}

} // namespace mpslab
