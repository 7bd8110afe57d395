// Row scaling that makes a non-symmetric matrix symmetric, when one exists:
//
//   find e_i > 0 with  e_i a_ij = e_j a_ji  for all i != j,  i.e. S = diag(e) A symmetric.
//
// Then A x = b  <=>  S x = diag(e) b, with the same x. Such an e exists exactly when the pattern is
// symmetric, a_ij a_ji > 0 on every off-diagonal pair, and the products of a_ij / a_ji around every
// cycle of the graph are 1 (the cycle condition for diagonal symmetrisability; Engel & Schneider
// 1973, "Cyclic and diagonal products on a matrix", Linear Algebra Appl. 7, 301-335). It is found
// along a breadth-first spanning tree of each connected component (e = 1 at the component's
// first row, e_j = e_i a_ij / a_ji down the tree) and then checked on every entry.
//
// The EMPS pressure matrix is of this kind (methods/ppe_system.hpp): with the averaged radius
// R_ij = R_ji, the size weight (L_j / L_i)^k and the pair density factor 2 / (rho_i + rho_j) (or
// 1 / rho_i), a_ij = -(L_j / L_i)^k f_ij w(r_ij, R_ij) and e_i = L_i^(2k) (times rho_i for the
// per-row density), up to one constant per component. S keeps the sign pattern and the row
// diagonal dominance of A (each row is multiplied by a positive number), so for a PPE matrix S is a
// symmetric diagonally dominant M-matrix: positive definite, and CG with an incomplete Cholesky
// preconditioner applies.
//
// O(nnz) per call (the transposed entry of each a_ij is found by one merge pass over the sorted
// rows); the work arrays are kept between calls.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <vector>

namespace mpslab {

class RowSymmetrisation {
public:
  // Relative mismatch |e_i a_ij - e_j a_ji| / max(|e_i a_ij|, |e_j a_ji|) accepted per entry.
  static constexpr double default_tolerance = 1e-10;

  // A in CSR with sorted columns (as the PPE assembly writes it). Returns false (and leaves scale()
  // unspecified) when no row scaling makes A symmetric within the tolerance.
  bool find(const SparseMatrix& A, double tolerance = default_tolerance);

  // e (one entry per row) after a successful find().
  const std::vector<double>& scale() const { return scale_; }
  // The largest relative mismatch of the last successful find() (0 for an exactly symmetrisable
  // A).
  double mismatch() const { return mismatch_; }
  // The connected component of each row (0, 1, ... in order of their first row) after a successful
  // find(): e is fixed up to one constant per component.
  const std::vector<int>& component() const { return component_; }

private:
  std::vector<double> transposed_; // a_ji at the position of a_ij
  std::vector<int> cursor_, queue_;
  std::vector<double> scale_;
  std::vector<int> component_;
  double mismatch_ = 0.0;
};

} // namespace mpslab
