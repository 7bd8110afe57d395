// Block-parallel modified diagonal incomplete Cholesky, "DIC" (Eisenstat 1981; Meijerink & van der
// Vorst 1977; Gustafsson 1978 for the row-sum modification; Saad 2003, "Iterative Methods for
// Sparse Linear Systems", sec. 10.3.2):
//
//   A = L_A + D_A + L_A^T (L_A strictly lower),   M = (D + L_A) D^{-1} (D + L_A^T),
//   d_i = a_ii - sum_{k<i} (a_ik / d_k) (a_ik + omega (u_k - a_ik)),   u_k = sum_{j>k} a_kj,
//
// i.e. only the pivots are computed: omega = 0 makes diag(M) = diag(A) (DIC(0)), omega = 1 makes
// the row sums of M equal those of A (the modified variant), which keeps the Poisson-like PPE's
// smooth error modes. The set-up is one pass over the lower triangle, O(nnz), no ordering step.
//
// The rows are cut into `blocks` contiguous ranges (one per OpenMP thread) and each block is
// factorised and applied on its own, ignoring the couplings between blocks (block Jacobi): the
// triangular sweeps run in parallel and the result depends only on the number of blocks.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <vector>

namespace mpslab {

class BlockIncompleteCholesky {
public:
  // Factorises A (CSR with sorted columns and a stored diagonal in every row). Throws
  // std::runtime_error on a non-positive diagonal; a pivot driven to (near) zero by the
  // modification falls back to a_ii.
  void factorise(const SparseMatrix& A, int blocks, double omega);

  // z = M^{-1} r, block by block in parallel; returns r . z (summed in block order).
  double apply(const double* r, double* z) const;

  int blocks() const { return static_cast<int>(block_start_.size()) - 1; }

private:
  std::vector<int> block_start_;
  std::vector<int> lower_start_; // CSR of the strictly lower part of A inside each block
  std::vector<int> lower_column_;
  std::vector<double> lower_value_;      // a_ik
  std::vector<double> inverse_diagonal_; // 1 / d_i
  mutable std::vector<double> partial_;
};

} // namespace mpslab
