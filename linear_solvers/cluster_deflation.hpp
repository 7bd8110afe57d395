// Deflation of the near-constant pressure mode of each cluster of large particles, for the CG of
// pcg_symmetrised_mic (deflated PCG: Nicolaides 1987, "Deflation of conjugate gradients with
// applications to boundary value problems", SIAM J. Numer. Anal. 24, 355-365; Saad, Yeung, Erhel &
// Guyomarc'h 2000, "A deflated version of the conjugate gradient algorithm", SIAM J. Sci. Comput.
// 21, 1909-1926, alg. 2.1; subdomain indicator vectors as in Vuik, Segal & Meijerink 1999, J.
// Comput. Phys. 152, 385-403). With Z (n x K), W = S Z and E = Z^T S Z:
//
//   start:  x += Z E^{-1} Z^T r,  r -= W E^{-1} Z^T r            (then Z^T r = 0)
//   each preconditioned residual:  z -> z - Z E^{-1} W^T z       (the search direction p = z + beta
//   p)
//
// The columns of Z are disjoint 0/1 indicators. Which: for S = diag(e) A (row_symmetrisation.hpp,
// e_i = L_i^2 up to one constant per connected component), a row is "large" when e_i > 2 e_min of
// its component (a particle more than sqrt 2 times the smallest); each connected cluster of large
// rows (in the graph of S) with its neighbour rows (a neighbour taken by two clusters goes to the
// one of the lower large row) is the support of one column. Why: the seed-comparison case's dry
// pile of 30 grains of 5 l0 and the wall rows under it form a region that is only weakly tied to
// the Dirichlet rows; its near-constant mode is the one outlier eigenvalue of M^{-1} S (0.12 among
// the water's spectrum [0.067, 3.42] on a dumped step) that MIC(0) misses and that cost 3 of 33
// iterations; that mode is about this indicator. A matrix without large rows (every uniform cloud)
// has K = 0 and the CG is unchanged. At most max_vectors columns: more clusters share columns
// (cluster c in column c K / clusters), still a valid deflation space. Set-up O(nnz + K^3), each
// iteration O(support + nnz(W) + K^2) extra.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <Eigen/Dense>

#include <vector>

namespace mpslab {

class ClusterDeflation {
public:
  static constexpr int max_vectors = 64;
  static constexpr double large_ratio = 2.0; // e_i / e_min of the component

  // S symmetric (CSR), e the row scaling that made it and `component` the connected component of
  // each row in the graph of S (both in the same order; RowSymmetrisation::component, which has
  // them for free; empty: searched here). Leaves K = 0 when no row is large or E is not positive
  // definite.
  void build(const SparseMatrix& S, const std::vector<double>& e,
             const std::vector<int>& component = {});

  int vectors() const { return static_cast<int>(support_start_.size()) - 1; }
  bool active() const { return vectors() > 0; }
  // The rows of all supports (each in one support).
  int support_rows() const { return active() ? support_start_.back() : 0; }

  // x += Z E^{-1} Z^T r, r -= W E^{-1} Z^T r.
  void start(double* x, double* r) const;
  // z -= Z E^{-1} W^T z.
  void project(double* z) const;

private:
  // Z: column k is 1 on support_row_[support_start_[k] .. support_start_[k+1]).
  std::vector<int> support_start_, support_row_;
  // W = S Z: column k has w_value_ at w_row_ over [w_start_[k], w_start_[k+1]).
  std::vector<int> w_start_, w_row_;
  std::vector<double> w_value_;
  Eigen::LLT<Eigen::MatrixXd> E_;
  mutable Eigen::VectorXd c_;
};

} // namespace mpslab
