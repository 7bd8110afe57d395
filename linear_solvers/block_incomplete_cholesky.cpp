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
  partition_ = partition;
  const int* rows = partition_.rows.data();
  const int nb = partition_.parts();
  position_.resize(static_cast<std::size_t>(n));
  diagonal_at_.assign(static_cast<std::size_t>(n), -1);
  upper_.assign(static_cast<std::size_t>(n), 0.0);
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  std::vector<int> bad(static_cast<std::size_t>(nb) + 1, -1); // a non-positive diagonal, per part
  int out_of_order = 0;                                       // rows not already in the sweep order
#pragma omp parallel num_threads(nb)
  {
#pragma omp for schedule(static) reduction(+ : out_of_order)
    for (int at = 0; at < n; ++at) {
      position_[rows[at]] = at;
      // In the sweep order: row `at` is row at of A, split at its diagonal (the columns before
      // it, then the diagonal, then the columns after it).
      bool in_order = rows[at] == at && A.isCompressed();
      int side = -1; // -1 before the diagonal, 0 at it, 1 after it
      for (int p = outer[at]; p < outer[at + 1] && in_order; ++p) {
        const int now = column[p] < at ? -1 : (column[p] == at ? 0 : 1);
        in_order = now >= side && !(now == 0 && side == 0);
        side = now;
      }
      out_of_order += !in_order;
    }
#pragma omp single
    {
      if (out_of_order == 0) {
        start_ = outer;
        column_ = column;
        value_ = A.valuePtr();
        own_start_ = {};
        own_column_ = {};
        own_value_ = {};
      } else {
        copy_in_sweep_order(A);
      }
    }
    // The diagonal's place and u_k, the sum of the upper part.
#pragma omp for schedule(static)
    for (int at = 0; at < n; ++at) {
      const int i = rows[at];
      for (int p = start_[at]; p < start_[at + 1]; ++p) {
        if (column_[p] == i)
          diagonal_at_[at] = p;
        else if (position_[column_[p]] > at)
          upper_[i] += value_[p];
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
      throw std::runtime_error(
          "block incomplete Cholesky: non-positive or missing diagonal in row " +
          std::to_string(row));
  partial_.assign(static_cast<std::size_t>(nb) + 1, 0.0);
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

int BlockIncompleteCholesky::pivots(int lo, int hi, double omega) {
  for (int at = lo; at < hi; ++at) {
    const int i = partition_.rows[at];
    const int diagonal = diagonal_at_[at];
    const double a_ii = diagonal < 0 ? 0.0 : value_[diagonal];
    if (!(a_ii > 0.0))
      return i;
    double d = a_ii;
    for (int p = start_[at]; p < diagonal; ++p) {
      const int k = column_[p];
      const double a_ik = value_[p];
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
