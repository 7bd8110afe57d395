// Block-parallel modified DIC: see block_incomplete_cholesky.hpp for the formulas.
#include "linear_solvers/block_incomplete_cholesky.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mpslab {

void BlockIncompleteCholesky::factorise(const SparseMatrix& A, int blocks, double omega) {
  RowPartition partition;
  partition_by_level_sets(A, blocks, partition);
  factorise(A, partition, omega);
}

void BlockIncompleteCholesky::factorise(const SparseMatrix& A, const RowPartition& partition,
                                        double omega) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const double* value = A.valuePtr();
  partition_ = partition;
  const int* rows = partition_.rows.data();
  const int nb = partition_.parts();
  position_.resize(static_cast<std::size_t>(n));
  lower_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  diagonal_.assign(static_cast<std::size_t>(n), 0.0);
  upper_.assign(static_cast<std::size_t>(n), 0.0);
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  std::vector<int> bad(static_cast<std::size_t>(nb) + 1, -1); // a non-positive diagonal, per part
#pragma omp parallel num_threads(nb)
  {
#pragma omp for schedule(static)
    for (int at = 0; at < n; ++at)
      position_[rows[at]] = at;
      // In the sweep order: the diagonal, u_k (the upper row sums) and the size of the lower part.
#pragma omp for schedule(static)
    for (int at = 0; at < n; ++at) {
      const int i = rows[at];
      int count = 0;
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const int k = column[p];
        if (k == i)
          diagonal_[i] = value[p];
        else if (position_[k] < at)
          ++count;
        else
          upper_[i] += value[p];
      }
      lower_start_[at + 1] = count;
    }
#pragma omp single
    {
      for (int at = 0; at < n; ++at)
        lower_start_[at + 1] += lower_start_[at];
      lower_column_.resize(static_cast<std::size_t>(lower_start_[n]));
      lower_value_.resize(static_cast<std::size_t>(lower_start_[n]));
    }
#pragma omp for schedule(static)
    for (int at = 0; at < n; ++at) {
      const int i = rows[at];
      int q = lower_start_[at];
      for (int p = outer[i]; p < outer[i + 1]; ++p)
        if (column[p] != i && position_[column[p]] < at) {
          lower_column_[q] = column[p];
          lower_value_[q++] = value[p];
        }
    }
    // The pivots: the interiors in parallel, then the separator.
#pragma omp for schedule(static, 1)
    for (int b = 0; b < nb; ++b)
      bad[b] = pivots(partition_.part_start[b], partition_.part_start[b + 1], omega);
  }
  bad[nb] = pivots(partition_.part_start[nb], n, omega);
  for (int row : bad)
    if (row >= 0)
      throw std::runtime_error("block incomplete Cholesky: non-positive diagonal in row " +
                               std::to_string(row));
  partial_.assign(static_cast<std::size_t>(nb) + 1, 0.0);
}

int BlockIncompleteCholesky::pivots(int lo, int hi, double omega) {
  for (int at = lo; at < hi; ++at) {
    const int i = partition_.rows[at];
    const double a_ii = diagonal_[i];
    if (!(a_ii > 0.0))
      return i;
    double d = a_ii;
    for (int p = lower_start_[at]; p < lower_start_[at + 1]; ++p) {
      const int k = lower_column_[p];
      const double a_ik = lower_value_[p];
      d -= a_ik * inverse_diagonal_[k] * (a_ik + omega * (upper_[k] - a_ik));
    }
    if (!(d > 1e-3 * a_ii))
      d = a_ii;
    inverse_diagonal_[i] = 1.0 / d;
  }
  return -1;
}

void BlockIncompleteCholesky::forward(int lo, int hi, const double* r, double* z) const {
  for (int at = lo; at < hi; ++at) { // (D + L) w = r
    const int i = partition_.rows[at];
    double w = r[i];
    for (int p = lower_start_[at]; p < lower_start_[at + 1]; ++p)
      w -= lower_value_[p] * z[lower_column_[p]];
    z[i] = w * inverse_diagonal_[i];
  }
}

void BlockIncompleteCholesky::backward(int lo, int hi, double* z) const {
  for (int at = hi - 1; at >= lo; --at) { // (D + L^T) z = D w, column by column
    const double zj = z[partition_.rows[at]];
    for (int p = lower_start_[at]; p < lower_start_[at + 1]; ++p) {
      const int k = lower_column_[p];
      z[k] -= inverse_diagonal_[k] * lower_value_[p] * zj;
    }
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
#pragma omp parallel num_threads(blocks())
  {
    const double rz = apply_in_team(r, z);
    if (omp_get_thread_num() == 0)
      sum = rz;
  }
  return sum;
}

double BlockIncompleteCholesky::apply_in_team(const double* r, double* z) const {
  // The interiors in parallel (block b on thread b of a team of blocks() threads), the separator
  // (last, coupled to all of them) on thread 0.
  const int nb = blocks();
  const int t = omp_get_thread_num(), team = omp_get_num_threads();
  const auto& start = partition_.part_start;
  const int n = static_cast<int>(partition_.rows.size());
  for (int b = t; b < nb; b += team)
    forward(start[b], start[b + 1], r, z);
#pragma omp barrier
  if (t == 0) {
    forward(start[nb], n, r, z);
    backward(start[nb], n, z);
    partial_[nb] = dot(start[nb], n, r, z);
  }
#pragma omp barrier
  for (int b = t; b < nb; b += team) {
    backward(start[b], start[b + 1], z);
    partial_[b] = dot(start[b], start[b + 1], r, z);
  }
#pragma omp barrier
  double sum = 0.0;
  for (double part : partial_)
    sum += part;
  return sum;
}

} // namespace mpslab
