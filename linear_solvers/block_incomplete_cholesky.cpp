// Block-parallel MIC(0): see block_incomplete_cholesky.hpp for the formulas.
#include "linear_solvers/block_incomplete_cholesky.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mpslab {
namespace {

// Factorises rows [lo, hi) of `work` (a copy of A's values) in place; d receives the pivots.
void factorise_block(const SparseMatrix& A, int lo, int hi, double omega,
                     const std::vector<int>& diagonal, std::vector<double>& work,
                     std::vector<double>& d) {
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const double* original = A.valuePtr();
  std::vector<int> marker(static_cast<std::size_t>(hi - lo), -1);
  for (int i = lo; i < hi; ++i) {
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (column[p] >= lo && column[p] < hi)
        marker[column[p] - lo] = p;
    double dropped = 0.0;
    for (int p = outer[i]; p < outer[i + 1] && column[p] < i; ++p) {
      const int k = column[p];
      if (k < lo)
        continue;
      const double l = work[p] / d[k];
      work[p] = l;
      for (int q = diagonal[k] + 1; q < outer[k + 1] && column[q] < hi; ++q) {
        const double fill = l * work[q];
        const int at = marker[column[q] - lo];
        if (at >= 0)
          work[at] -= fill;
        else
          dropped += fill;
      }
    }
    double pivot = work[diagonal[i]] - omega * dropped;
    const double a_ii = original[diagonal[i]];
    if (!(a_ii > 0.0))
      throw std::runtime_error("block incomplete Cholesky: non-positive diagonal in row " +
                               std::to_string(i));
    // A pivot that the compensation drove to (near) zero falls back to the diagonal of A.
    if (!(pivot > 1e-3 * a_ii))
      pivot = a_ii;
    d[i] = pivot;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (column[p] >= lo && column[p] < hi)
        marker[column[p] - lo] = -1;
  }
}

} // namespace

void BlockIncompleteCholesky::factorise(const SparseMatrix& A, int blocks, double omega) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  blocks = std::max(1, std::min(blocks, std::max(1, n)));
  block_start_.resize(static_cast<std::size_t>(blocks) + 1);
  for (int b = 0; b <= blocks; ++b)
    block_start_[b] = static_cast<int>(static_cast<std::int64_t>(n) * b / blocks);
  std::vector<int> diagonal(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int* at = std::lower_bound(column + outer[i], column + outer[i + 1], i);
    if (at == column + outer[i + 1] || *at != i)
      throw std::runtime_error("block incomplete Cholesky: row " + std::to_string(i) +
                               " has no stored diagonal");
    diagonal[i] = static_cast<int>(at - column);
  }
  std::vector<double> work(A.valuePtr(), A.valuePtr() + A.nonZeros());
  std::vector<double> d(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static, 1) num_threads(blocks)
  for (int b = 0; b < blocks; ++b)
    factorise_block(A, block_start_[b], block_start_[b + 1], omega, diagonal, work, d);

  lower_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  lower_column_.clear();
  lower_value_.clear();
  for (int b = 0; b < blocks; ++b)
    for (int i = block_start_[b]; i < block_start_[b + 1]; ++i) {
      for (int p = outer[i]; p < diagonal[i]; ++p)
        if (column[p] >= block_start_[b]) {
          lower_column_.push_back(column[p]);
          lower_value_.push_back(work[p]);
        }
      lower_start_[i + 1] = static_cast<int>(lower_column_.size());
    }
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    inverse_diagonal_[i] = 1.0 / d[i];
  partial_.assign(static_cast<std::size_t>(blocks), 0.0);
}

double BlockIncompleteCholesky::apply(const double* r, double* z) const {
  const int nb = blocks();
#pragma omp parallel for schedule(static, 1) num_threads(nb)
  for (int b = 0; b < nb; ++b) {
    const int lo = block_start_[b], hi = block_start_[b + 1];
    for (int i = lo; i < hi; ++i) { // L y = r
      double y = r[i];
      for (int p = lower_start_[i]; p < lower_start_[i + 1]; ++p)
        y -= lower_value_[p] * z[lower_column_[p]];
      z[i] = y;
    }
    for (int i = lo; i < hi; ++i)
      z[i] *= inverse_diagonal_[i];
    for (int j = hi - 1; j >= lo; --j) { // L^T z = D^{-1} y, column by column
      const double zj = z[j];
      for (int p = lower_start_[j]; p < lower_start_[j + 1]; ++p)
        z[lower_column_[p]] -= lower_value_[p] * zj;
    }
    double dot = 0.0;
    for (int i = lo; i < hi; ++i)
      dot += r[i] * z[i];
    partial_[b] = dot;
  }
  double sum = 0.0;
  for (double part : partial_)
    sum += part;
  return sum;
}

} // namespace mpslab
