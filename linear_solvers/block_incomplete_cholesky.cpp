// Block-parallel modified DIC: see block_incomplete_cholesky.hpp for the formulas.
#include "linear_solvers/block_incomplete_cholesky.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mpslab {

void BlockIncompleteCholesky::factorise(const SparseMatrix& A, int blocks, double omega) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const double* value = A.valuePtr();
  blocks = std::max(1, std::min(blocks, std::max(1, n)));
  block_start_.resize(static_cast<std::size_t>(blocks) + 1);
  for (int b = 0; b <= blocks; ++b)
    block_start_[b] = static_cast<int>(static_cast<std::int64_t>(n) * b / blocks);
  // The strictly lower part inside the blocks, the diagonal and u_k (upper row sums in the block).
  lower_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  lower_column_.clear();
  lower_value_.clear();
  std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0), upper(diagonal);
  for (int b = 0; b < blocks; ++b) {
    const int lo = block_start_[b], hi = block_start_[b + 1];
    for (int i = lo; i < hi; ++i) {
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const int k = column[p];
        if (k == i)
          diagonal[i] = value[p];
        else if (k >= lo && k < i) {
          lower_column_.push_back(k);
          lower_value_.push_back(value[p]);
        } else if (k > i && k < hi)
          upper[i] += value[p];
      }
      lower_start_[i + 1] = static_cast<int>(lower_column_.size());
    }
  }
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a_ii = diagonal[i];
    if (!(a_ii > 0.0))
      throw std::runtime_error("block incomplete Cholesky: non-positive diagonal in row " +
                               std::to_string(i));
    double d = a_ii;
    for (int p = lower_start_[i]; p < lower_start_[i + 1]; ++p) {
      const int k = lower_column_[p];
      const double a_ik = lower_value_[p];
      d -= a_ik * inverse_diagonal_[k] * (a_ik + omega * (upper[k] - a_ik));
    }
    if (!(d > 1e-3 * a_ii))
      d = a_ii;
    inverse_diagonal_[i] = 1.0 / d;
  }
  partial_.assign(static_cast<std::size_t>(blocks), 0.0);
}

double BlockIncompleteCholesky::apply(const double* r, double* z) const {
  const int nb = blocks();
#pragma omp parallel for schedule(static, 1) num_threads(nb)
  for (int b = 0; b < nb; ++b) {
    const int lo = block_start_[b], hi = block_start_[b + 1];
    for (int i = lo; i < hi; ++i) { // (D + L) w = r
      double w = r[i];
      for (int p = lower_start_[i]; p < lower_start_[i + 1]; ++p)
        w -= lower_value_[p] * z[lower_column_[p]];
      z[i] = w * inverse_diagonal_[i];
    }
    for (int j = hi - 1; j >= lo; --j) { // (D + L^T) z = D w, column by column
      const double zj = z[j];
      for (int p = lower_start_[j]; p < lower_start_[j + 1]; ++p) {
        const int k = lower_column_[p];
        z[k] -= inverse_diagonal_[k] * lower_value_[p] * zj;
      }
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
