// Block-parallel modified incomplete Cholesky MIC(0) of a symmetric matrix A (Meijerink & van der
// Vorst 1977; Gustafsson 1978; Saad 2003, "Iterative Methods for Sparse Linear Systems",
// sec. 10.3):
//
//   A ~ M = L D L^T on the sparsity pattern of A (no fill-in), L unit lower triangular,
//   row i, k < i in the pattern:  l_ik = a_ik / d_k,  a_ij -= l_ik d_k l_jk  for j in the pattern,
//   d_i = a_ii - sum_k l_ik^2 d_k - omega * (sum of the dropped fill-in of row i)   (row-sum
//   compensation, omega = 0 is plain IC(0), omega = 1 the full MIC(0) of Gustafsson).
//
// The rows are cut into `blocks` contiguous ranges (one per OpenMP thread) and each block is
// factorised and applied on its own, ignoring the couplings between blocks (block Jacobi): the
// triangular sweeps run in parallel and the result depends only on the number of blocks. The
// factorisation is computed once per matrix, in O(nnz x row length).
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <vector>

namespace mpslab {

class BlockIncompleteCholesky {
public:
  // Factorises A (CSR with sorted columns and a stored diagonal in every row). Throws
  // std::runtime_error if a pivot is not positive.
  void factorise(const SparseMatrix& A, int blocks, double omega);

  // z = M^{-1} r, block by block in parallel; returns r . z (summed in block order).
  double apply(const double* r, double* z) const;

  int blocks() const { return static_cast<int>(block_start_.size()) - 1; }
  int block_begin(int b) const { return block_start_[b]; }
  int block_end(int b) const { return block_start_[b + 1]; }

private:
  std::vector<int> block_start_;
  std::vector<int> lower_start_; // CSR of the strictly lower part of L inside each block
  std::vector<int> lower_column_;
  std::vector<double> lower_value_; // l_ik
  std::vector<double> inverse_diagonal_;
  mutable std::vector<double> partial_;
};

} // namespace mpslab
