// Level-set partition of a matrix graph: see level_set_partition.hpp for the method.
#include "linear_solvers/level_set_partition.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace mpslab {
namespace {

// Breadth-first search from `start` over the rows not yet marked with `stamp`; appends the rows
// reached to `order` (sized n + 1, `size` rows used) level by level and returns the last one. It
// stops once `limit` rows are listed (the rows listed are then the first ones of the whole search).
// Rows marked `placed` (listed by an earlier search) are never entered, even along a one-sided
// coupling of a pattern that is not symmetric. The scan is branch-free: every column is written at
// the tail and the tail moves only for a new row.
// Marks: 0 unseen, 1, 2, ... seen by that probing search, `placed` in the level-set order.
constexpr int placed = std::numeric_limits<int>::max();

int breadth_first(const SparseMatrix& A, int start, int stamp, std::vector<int>& mark,
                  std::vector<int>& order, int& size, int limit) {
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  int* list = order.data();
  int head = size, tail = size;
  list[tail++] = start;
  mark[start] = stamp;
  while (head < tail && tail < limit) {
    const int i = list[head++];
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const int k = column[p];
      list[tail] = k;
      tail += mark[k] < stamp; // not yet seen by this search, and not placed
      mark[k] = std::max(mark[k], stamp);
    }
  }
  size = tail;
  return list[tail - 1];
}

} // namespace

int clamp_parts(int n, int parts, RowPartition& partition) {
  parts = std::max(1, std::min(parts, std::max(1, n)));
  partition.rows.resize(static_cast<std::size_t>(n));
  if (parts == 1) {
    partition.part_start = {0, n};
    for (int i = 0; i < n; ++i)
      partition.rows[i] = i;
  }
  return parts;
}

void partition_by_level_sets(const SparseMatrix& A, int parts, RowPartition& partition) {
  const int n = static_cast<int>(A.rows());
  parts = clamp_parts(n, parts, partition);
  if (parts == 1)
    return;
  // Level-set order, component by component; a probing search finds a pseudo-peripheral start.
  // (+1: the branch-free scan writes one column past the last row reached.)
  std::vector<int> mark(static_cast<std::size_t>(n), 0), order(static_cast<std::size_t>(n) + 1),
      probe(static_cast<std::size_t>(n) + 1);
  // Two parts read only the first n / 2 rows of the order (part 0 has no separator rows, so both
  // cuts below lie at or before n / 2): the search stops there and the rows it did not reach follow
  // in index order (the same partition as from the whole search, for half its cost).
  const int needed = parts == 2 ? n / 2 + 1 : n;
  int stamp = 0, placed_count = 0;
  for (int first = 0; first < n && placed_count < needed; ++first) {
    if (mark[first] == placed)
      continue;
    int probed = 0; // one probing search: its last row starts the real one
    const int start = breadth_first(A, first, ++stamp, mark, probe, probed, n + 1);
    breadth_first(A, start, placed, mark, order, placed_count, needed);
  }
  for (int i = 0; i < n; ++i)
    if (mark[i] != placed)
      order[placed_count++] = i;
  // Cut the level-set order into ranges; a row next to a row of an earlier part is a separator
  // row (part `parts`). The cuts are made twice: equal ranges first, then ranges that leave equal
  // interiors once each part's separator rows are taken out (the interiors are swept in parallel).
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  std::vector<int> part_of(static_cast<std::size_t>(n)), count;
  std::vector<std::int64_t> cut(static_cast<std::size_t>(parts) + 1);
  for (int b = 0; b <= parts; ++b)
    cut[b] = static_cast<std::int64_t>(n) * b / parts;
  for (int pass = 0; pass < 2; ++pass) {
    for (int b = 0; b < parts; ++b)
      for (std::int64_t at = cut[b]; at < cut[b + 1]; ++at)
        part_of[order[at]] = b;
    count.assign(static_cast<std::size_t>(parts) + 1, 0);
    std::vector<std::int64_t> separator_of(static_cast<std::size_t>(parts), 0);
    // The O(nnz) test in parallel over rows, the O(n) counts serially (exact, any thread count).
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
      bool separator = false;
      for (int p = outer[i]; p < outer[i + 1] && !separator; ++p)
        separator = part_of[column[p]] < part_of[i];
      mark[i] = separator ? parts : part_of[i];
    }
    for (int i = 0; i < n; ++i) {
      ++count[mark[i]];
      separator_of[part_of[i]] += mark[i] == parts;
    }
    const std::int64_t interior = (n - count[parts]) / parts;
    for (int b = 0; b + 1 < parts; ++b)
      cut[b + 1] = std::min<std::int64_t>(n, cut[b] + interior + separator_of[b]);
  }
  partition.part_start.assign(static_cast<std::size_t>(parts) + 1, 0);
  for (int b = 0; b < parts; ++b)
    partition.part_start[b + 1] = partition.part_start[b] + count[b];
  std::vector<int> fill(partition.part_start);
  for (int i = 0; i < n; ++i)
    partition.rows[fill[mark[i]]++] = i;
}

void permute_symmetrically(const SparseMatrix& A, const std::vector<int>& rows, SparseMatrix& B) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const double* value = A.valuePtr();
  std::vector<int> position(static_cast<std::size_t>(n));
  B.resize(n, n);
  B.resizeNonZeros(static_cast<Eigen::Index>(outer[n] - outer[0]));
  int* start = B.outerIndexPtr();
  int* inner = B.innerIndexPtr();
  double* entry = B.valuePtr();
  start[0] = 0;
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int at = 0; at < n; ++at) {
      position[rows[at]] = at;
      start[at + 1] = outer[rows[at] + 1] - outer[rows[at]];
    }
#pragma omp single
    for (int at = 0; at < n; ++at)
      start[at + 1] += start[at];
#pragma omp for schedule(static)
    for (int at = 0; at < n; ++at) {
      const int i = rows[at];
      int q = start[at];
      // The entries before `at` in the new order, then the diagonal, then the entries after it,
      // each in A's entry order: one pass writes the first kind forward from the row's start and
      // the others backward from its end (no branch), then that tail is reversed and the diagonal
      // moved to its front.
      const int end = start[at + 1];
      int low = q, high = end;
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const int k = position[column[p]];
        const bool before = k < at;
        const int to = before ? low : high - 1;
        inner[to] = k;
        entry[to] = value[p];
        low += before;
        high -= !before;
      }
      std::reverse(inner + low, inner + end);
      std::reverse(entry + low, entry + end);
      int d = low;
      while (d < end && inner[d] != at)
        ++d;
      if (d < end) {
        std::rotate(inner + low, inner + d, inner + d + 1);
        std::rotate(entry + low, entry + d, entry + d + 1);
      }
    }
  }
}

RowPartition contiguous(const RowPartition& partition) {
  RowPartition result;
  result.part_start = partition.part_start;
  result.rows.resize(partition.rows.size());
  for (std::size_t at = 0; at < result.rows.size(); ++at)
    result.rows[at] = static_cast<int>(at);
  return result;
}

} // namespace mpslab
