// Block-parallel modified DIC: see block_incomplete_cholesky.hpp for the formulas.
#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/row_range_partition.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

namespace mpslab {

void BlockIncompleteCholesky::factorise(const SparseMatrix& A, int blocks, double omega) {
  RowPartition partition;
  partition_for_sweeps(A, blocks, partition);
  factorise(A, partition, omega);
}

void BlockIncompleteCholesky::factorise(const SparseMatrix& A, const RowPartition& partition,
                                        double omega) {
  const int n = static_cast<int>(A.rows());
  partition_ = partition;
  const int* rows = partition_.rows.data();
  diagonal_at_.resize(static_cast<std::size_t>(n));
  upper_.resize(static_cast<std::size_t>(n));
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  // In place when the sweep order is the row order and A is compressed; each row's split at its
  // diagonal is then checked on the way (a row that is not split sends A to the copy).
  bool in_place = A.isCompressed();
  for (int at = 0; at < n && in_place; ++at)
    in_place = rows[at] == at;
  if (in_place) {
    start_ = A.outerIndexPtr();
    column_ = A.innerIndexPtr();
    value_ = A.valuePtr();
    own_start_ = {};
    own_column_ = {};
    own_value_ = {};
    if (all_pivots(omega, true)) {
      find_separator_couplings();
      return;
    }
  }
  position_.resize(static_cast<std::size_t>(n));
  for (int at = 0; at < n; ++at)
    position_[rows[at]] = at;
  copy_in_sweep_order(A);
  all_pivots(omega, false);
  find_separator_couplings();
}

bool BlockIncompleteCholesky::all_pivots(double omega, bool check_split) {
  // The interiors in parallel, then the separator (coupled to all of them).
  const int nb = partition_.parts();
  const int n = static_cast<int>(partition_.rows.size());
  std::vector<int> status(static_cast<std::size_t>(nb) + 1, split_rows);
#pragma omp parallel for num_threads(nb) schedule(static, 1)
  for (int b = 0; b < nb; ++b)
    status[b] = pivots(partition_.part_start[b], partition_.part_start[b + 1], omega, check_split);
  if (std::all_of(status.begin(), status.end() - 1, [](int s) { return s == split_rows; }))
    status[nb] = pivots(partition_.part_start[nb], n, omega, check_split);
  for (int s : status)
    if (s >= 0)
      throw std::runtime_error(
          "block incomplete Cholesky: non-positive or missing diagonal in row " +
          std::to_string(s));
  partial_.assign(static_cast<std::size_t>(nb) + 1, 0.0);
  return std::all_of(status.begin(), status.end(), [](int s) { return s == split_rows; });
}

void BlockIncompleteCholesky::copy_in_sweep_order(const SparseMatrix& A) {
  const int n = static_cast<int>(A.rows());
  const int* rows = partition_.rows.data();
  own_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int at = 0; at < n; ++at) {
    const int i = rows[at];
    const Eigen::Index count =
        A.isCompressed() ? A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i] : A.innerNonZeroPtr()[i];
    own_start_[at + 1] = own_start_[at] + static_cast<int>(count);
  }
  own_column_.resize(static_cast<std::size_t>(own_start_[n]));
  own_value_.resize(static_cast<std::size_t>(own_start_[n]));
  std::vector<int> key;
  for (int at = 0; at < n; ++at) {
    const int first = own_start_[at];
    key.clear();
    int q = first;
    for (SparseMatrix::InnerIterator it(A, rows[at]); it; ++it, ++q) {
      key.push_back(position_[it.col()]);
      own_value_[q] = it.value();
    }
    sort_row(key.data(), own_value_.data() + first, static_cast<int>(key.size()));
    for (std::size_t k = 0; k < key.size(); ++k)
      own_column_[first + static_cast<int>(k)] = rows[key[k]];
  }
  start_ = own_start_.data();
  column_ = own_column_.data();
  value_ = own_value_.data();
}

int BlockIncompleteCholesky::pivots(int lo, int hi, double omega, bool check_split) {
  for (int at = lo; at < hi; ++at) {
    const int i = partition_.rows[at];
    const int end = start_[at + 1];
    // The lower part, up to the diagonal:
    //   d_i = a_ii - sum_k (a_ik / d_k) (a_ik + omega (u_k - a_ik)).
    double sum = 0.0;
    int p = start_[at];
    for (; p < end && column_[p] != i; ++p) {
      const int k = column_[p];
      if (check_split && k > at)
        return not_split;
      const double a_ik = value_[p];
      sum += a_ik * inverse_diagonal_[k] * (a_ik + omega * (upper_[k] - a_ik));
    }
    if (p == end)
      return i; // no diagonal
    diagonal_at_[at] = p;
    const double a_ii = value_[p];
    if (!(a_ii > 0.0))
      return i;
    double u = 0.0; // u_i, the sum of the upper part
    for (++p; p < end; ++p) {
      if (check_split && column_[p] < at)
        return not_split;
      u += value_[p];
    }
    upper_[i] = u;
    double d = a_ii - sum;
    if (!(d > 1e-3 * a_ii))
      d = a_ii;
    inverse_diagonal_[i] = 1.0 / d;
  }
  return split_rows;
}

void BlockIncompleteCholesky::forward(int lo, int hi, const double* r, double* z) const {
  for (int at = lo; at < hi; ++at) { // (D + L) w = r
    const int i = partition_.rows[at];
    double w = r[i];
    for (int p = start_[at]; p < diagonal_at_[at]; ++p)
      w -= value_[p] * z[column_[p]];
    z[i] = w * inverse_diagonal_[i];
  }
}

void BlockIncompleteCholesky::backward(int lo, int hi, double* z) const {
  for (int at = hi - 1; at >= lo; --at) { // (D + L^T) z = D w, row by row
    const int i = partition_.rows[at];
    double s = 0.0; // from the far end in, so the row just solved (z_{i+1}) enters the sum last
    for (int p = start_[at + 1] - 1; p > diagonal_at_[at]; --p)
      s += value_[p] * z[column_[p]];
    z[i] -= inverse_diagonal_[i] * s;
  }
}

double BlockIncompleteCholesky::dot(int lo, int hi, const double* r, const double* z) const {
  double sum = 0.0;
  for (int at = lo; at < hi; ++at)
    sum += r[partition_.rows[at]] * z[partition_.rows[at]];
  return sum;
}

double BlockIncompleteCholesky::apply(const double* r, double* z) const {
  double sum = 0.0;
  reset_flags();
#pragma omp parallel num_threads(blocks())
  {
    sweep_in_team(r, z, 1);
#pragma omp barrier
    if (omp_get_thread_num() == 0)
      sum = rz_after_barrier();
  }
  return sum;
}

namespace {

// Waits until a flag reaches the generation (acquire: what was written before it is seen); spins,
// and yields now and then in case the team has more threads than the machine has cores.
void wait_for(const std::atomic<long>& flag, long generation) {
  for (long spins = 1; flag.load(std::memory_order_acquire) < generation; ++spins)
    if (spins % 4096 == 0)
      std::this_thread::yield();
}

} // namespace

void BlockIncompleteCholesky::sweep_in_team(const double* r, double* z, long generation) const {
  const int nb = blocks();
  const int t = omp_get_thread_num();
  const auto [first, last] = blocks_of(t, omp_get_num_threads());
  const auto& start = partition_.part_start;
  const int n = static_cast<int>(partition_.rows.size());
  for (int b = first; b < last; ++b) {
    forward(start[b], ready_at_[b], r, z);
    flags_[b].generation.store(generation, std::memory_order_release);
    forward(ready_at_[b], start[b + 1], r, z);
  }
  if (t == 0) {
    for (int b = 0; b < nb; ++b)
      wait_for(flags_[b].generation, generation);
    forward(start[nb], n, r, z);
    backward(start[nb], n, z);
    partial_[nb] = dot(start[nb], n, r, z);
    flags_[nb].generation.store(generation, std::memory_order_release);
  }
  for (int b = first; b < last; ++b) {
    backward(early_from_[b], start[b + 1], z);
    wait_for(flags_[nb].generation, generation);
    backward(start[b], early_from_[b], z);
    partial_[b] = dot(start[b], start[b + 1], r, z);
  }
}

double BlockIncompleteCholesky::rz_after_barrier() const {
  double sum = 0.0;
  for (double part : partial_)
    sum += part;
  return sum;
}

void BlockIncompleteCholesky::reset_flags() const {
  for (int b = 0; b <= blocks(); ++b)
    flags_[b].generation.store(0, std::memory_order_relaxed);
}

void BlockIncompleteCholesky::find_separator_couplings() {
  const int nb = blocks();
  const auto& start = partition_.part_start;
  const int n = static_cast<int>(partition_.rows.size());
  const int separator = start[nb];
  ready_at_.assign(start.begin(), start.end() - 1);
  early_from_.assign(start.begin(), start.end() - 1);
  flags_ = std::make_unique<Flag[]>(static_cast<std::size_t>(nb) + 1);
  if (nb == 1)
    return;
  // The position of a column: A's own numbering in place, position_ in the copy.
  const bool in_place = own_start_.empty();
  auto position = [&](int column) { return in_place ? column : position_[column]; };
  auto block_of = [&](int at) {
    return static_cast<int>(std::upper_bound(start.begin(), start.end(), at) - start.begin()) - 1;
  };
  // What the separator rows read (and, for a pattern that is not symmetric, are read by).
  for (int at = separator; at < n; ++at) {
    for (int p = start_[at]; p < start_[at + 1]; ++p) {
      const int k = position(column_[p]);
      if (k < separator) {
        const int b = block_of(k);
        ready_at_[b] = std::max(ready_at_[b], k + 1);
        early_from_[b] = std::max(early_from_[b], k + 1);
      }
    }
  }
  // The interior rows whose backward sweep reads the separator (an upper column in it).
#pragma omp parallel for num_threads(nb) schedule(static, 1)
  for (int b = 0; b < nb; ++b)
    for (int at = start[b + 1] - 1; at >= early_from_[b]; --at) {
      bool reads = false;
      for (int p = diagonal_at_[at] + 1; p < start_[at + 1]; ++p)
        reads = reads || position(column_[p]) >= separator;
      if (reads) {
        early_from_[b] = at + 1;
        break;
      }
    }
}

} // namespace mpslab
