// mpslab's own preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad 2003, alg. 9.1)
// for the symmetric positive definite classic PPE, with the block-parallel modified diagonal
// incomplete Cholesky of block_incomplete_cholesky.hpp (one block per OpenMP thread: ranges of
// rows with a separator swept last, or breadth-first level sets where that separator is large,
// row_range_partition.hpp; relaxation omega = 0.95):
//   r = b - A x,  z = M^{-1} r,  p = z;  repeat  q = A p,  alpha = (r.z) / (p.q),  x += alpha p,
//   r -= alpha q,  z = M^{-1} r,  beta = (r.z)_new / (r.z),  p = z + beta p
// until ||r|| <= tolerance ||b||; then the true residual ||b - Ax|| / ||b|| is checked and the
// method restarts from the current iterate if it misses (solver_support.hpp). The set-up is
// O(nnz) (the partition too), cheap enough to redo every step; x on entry is the warm start.
// On more than one thread the system is solved in the partition's sweep order (B = P A P^T, P b,
// P x: permute_symmetrically), so every thread's interior is one contiguous block of each vector
// and of the matrix, and the iteration runs in one parallel region (team_cg.hpp); told a lattice
// order of the rows (compute with lattice_order, as the PPE assembly gives it) the row ranges are
// ranges of that order, whose separator is shorter and whose DIC needs fewer iterations than the
// row numbering's (textbook dam break on 2 threads: 75 against about 260 separator rows, 20.6
// against 22.2 iterations). One thread ignores it: permuting costs it about what it saves. Every
// dot product is summed in a fixed order, so the result depends on the thread count only; one
// thread solves A itself, in its own order.
//
// pcg_symmetrised_mic: the same CG for a general matrix that a row scaling makes symmetric (the
// EMPS PPE, row_symmetrisation.hpp): it runs on S = diag(e) A, S x = diag(e) b (same x), with the
// DIC of S, and stops on the residual of the original system, ||b - Ax|| = ||diag(e)^{-1} (e b -
// S x)||, so the tolerance means what it means for every other solver. S is a scaled copy of A
// (nnz values and indices); a matrix declared symmetric runs exactly as in pcg_block_mic, and a
// general matrix with no such scaling is refused. Where e has rows of particles more than sqrt 2
// times the smallest, the CG is deflated by the indicator of each cluster of them and its neighbour
// rows (cluster_deflation.hpp: the seed-comparison case's dry pile of grains is a weakly grounded
// region whose near-constant mode MIC misses); a matrix without such rows runs as before, bit for
// bit.
#include "linear_solvers/backends.hpp"
#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/cluster_deflation.hpp"
#include "linear_solvers/row_range_partition.hpp"
#include "linear_solvers/row_symmetrisation.hpp"
#include "linear_solvers/solver_support.hpp"
#include "linear_solvers/team_cg.hpp"

#include <omp.h>

#include <cmath>

namespace mpslab {
namespace {

constexpr double relaxation = 0.95;

class PcgBlockMic final : public LinearSolver {
public:
  PcgBlockMic(const LinearSolverSettings& settings, bool symmetrise)
      : settings_(settings), symmetrise_(symmetrise) {}

  void compute(const SparseMatrix& A, MatrixSymmetry symmetry) override {
    compute(A, symmetry, {});
  }

  void compute(const SparseMatrix& A, MatrixSymmetry symmetry,
               std::span<const int> lattice_order) override {
    detail::require_square(A, name());
    if (!symmetrise_)
      detail::require_symmetric(symmetry, name(), "conjugate gradients needs a symmetric matrix");
    computed_ = false;
    inverse_scale_.clear();
    // The caller's matrix is used in place (no copy: it is the largest array of the solve) when
    // it is compressed, as the PPE assembly leaves it; it must then outlive the solves, as
    // PETSc's KSPSetOperators asks.
    if (symmetry == MatrixSymmetry::general) {
      own_ = A;
      own_.makeCompressed();
      if (!symmetrisation_.find(own_))
        throw SolverRefusal(name() + " refuses a general matrix that no positive row scaling "
                                     "makes symmetric (e_i a_ij = e_j a_ji); use "
                                     "eigen_bicgstab_ilut, umfpack or petsc");
      const auto& e = symmetrisation_.scale();
      inverse_scale_.resize(e.size());
      for (Eigen::Index i = 0; i < own_.outerSize(); ++i) {
        const auto row = static_cast<std::size_t>(i);
        inverse_scale_[row] = 1.0 / e[row];
        for (int p = own_.outerIndexPtr()[i]; p < own_.outerIndexPtr()[i + 1]; ++p)
          own_.valuePtr()[p] *= e[row];
      }
      A_ = &own_;
    } else if (A.isCompressed()) {
      A_ = &A;
      own_ = SparseMatrix();
    } else {
      own_ = A;
      own_.makeCompressed();
      A_ = &own_;
    }
    threads_ = omp_get_max_threads();
    RowPartition partition;
    // One thread solves A in its own order: the permutation to the lattice order costs it about
    // what the iterations save.
    partition_for_sweeps(*A_, threads_, partition, 0.125,
                         threads_ > 1 ? lattice_order : std::span<const int>());
    order_.clear();
    scale_.clear();
    component_.clear();
    if (!inverse_scale_.empty()) {
      scale_ = symmetrisation_.scale();
      component_ = symmetrisation_.component();
    }
    if (partition.parts() > 1) { // solve in the sweep order: B = P A P^T
      permute_symmetrically(*A_, partition.rows, permuted_);
      if (A_ == &own_)
        own_ = SparseMatrix(); // not needed past the permutation
      A_ = &permuted_;
      order_ = partition.rows;
      if (!inverse_scale_.empty()) {
        const std::vector<double> e = scale_, inverse = inverse_scale_;
        const std::vector<int> label = component_;
        for (std::size_t at = 0; at < order_.size(); ++at) {
          const auto row = static_cast<std::size_t>(order_[at]);
          scale_[at] = e[row];
          inverse_scale_[at] = inverse[row];
          component_[at] = label[row];
        }
      }
      partition = contiguous(partition);
    }
    preconditioner_.factorise(*A_, partition, relaxation);
    deflation_.build(*A_, scale_, component_); // no large rows (or no scale): inactive
    computed_ = true;
  }

  SolveResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    detail::require_computed(computed_, computed_ ? A_->rows() : 0, b, name());
    SolveResult result;
    if (detail::solve_zero_rhs(b, x, result))
      return result;
    detail::prepare_guess(b, x);
    if (order_.empty())
      return solve_in_order(b, x, result);
    permuted_b_.resize(b.size());
    permuted_x_.resize(x.size());
    for (std::size_t at = 0; at < order_.size(); ++at) {
      permuted_b_[static_cast<Eigen::Index>(at)] = b[order_[at]];
      permuted_x_[static_cast<Eigen::Index>(at)] = x[order_[at]];
    }
    solve_in_order(permuted_b_, permuted_x_, result);
    for (std::size_t at = 0; at < order_.size(); ++at)
      x[order_[at]] = permuted_x_[static_cast<Eigen::Index>(at)];
    return result;
  }

  std::string name() const override {
    return symmetrise_ ? "pcg_symmetrised_mic" : "pcg_block_mic";
  }

  std::string describe() const override {
    const std::string on = inverse_scale_.empty()
                               ? ""
                               : " on the row-scaled symmetric diag(e) A (max mismatch " +
                                     detail::format_double(symmetrisation_.mismatch()) + ")";
    const std::string deflated = deflation_.active()
                                     ? ", deflated on " + std::to_string(deflation_.vectors()) +
                                           " large-particle cluster(s) (" +
                                           std::to_string(deflation_.support_rows()) + " rows)"
                                     : "";
    return "mpslab conjugate gradients" + on + deflated +
           ", block-parallel modified diagonal incomplete Cholesky (DIC) "
           "(omega " +
           detail::format_double(relaxation) + ", " + std::to_string(threads_) +
           (threads_ == 1 ? " block"
                          : " blocks (row ranges, or level sets) and a separator, solved in their "
                            "order") +
           "), stop at true ||b-Ax||/||b|| <= " + detail::format_double(settings_.tolerance) +
           ", max " + std::to_string(settings_.max_iterations) + " iterations";
  }

private:
  // The solve in the order of A_ (b and x permuted by the caller when A_ is P A P^T).
  SolveResult solve_in_order(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveResult& result) {
    const int n = static_cast<int>(b.size());
    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
    const double b_norm =
        std::sqrt(ordered_sum(n, threads_, partial_, [&](int i) { return b[i] * b[i]; }));
    const Eigen::VectorXd& rhs = scaled_rhs(b);
    result.relative_residual = residual(rhs, x) / b_norm;
    for (int run = 0; run <= detail::max_true_residual_restarts; ++run) {
      if (result.relative_residual <= settings_.tolerance)
        break;
      const int budget = settings_.max_iterations - result.iterations;
      if (budget <= 0)
        break;
      const int done = iterate(x, b_norm, budget);
      result.iterations += done;
      result.relative_residual = residual(rhs, x) / b_norm;
      if (!std::isfinite(result.relative_residual) || done == 0)
        break;
    }
    result.converged =
        std::isfinite(result.relative_residual) && result.relative_residual <= settings_.tolerance;
    return result;
  }

  // diag(e) b when A was scaled, else b itself.
  const Eigen::VectorXd& scaled_rhs(const Eigen::VectorXd& b) {
    if (inverse_scale_.empty())
      return b;
    rhs_.resize(b.size());
    for (Eigen::Index i = 0; i < b.size(); ++i)
      rhs_[i] = scale_[static_cast<std::size_t>(i)] * b[i];
    return rhs_;
  }

  // The residual of the original system from that of the scaled one, r_i / e_i (r_i unscaled).
  double original(int i, double ri) const {
    return inverse_scale_.empty() ? ri : ri * inverse_scale_[static_cast<std::size_t>(i)];
  }

  // r = b - A x (A and b as solved, i.e. scaled); returns the norm of the original residual.
  double residual(const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
    return std::sqrt(ordered_sum(static_cast<int>(b.size()), threads_, partial_, [&](int i) {
      const double ri = b[i] - row_times(i, x.data());
      r_[i] = ri;
      const double oi = original(i, ri);
      return oi * oi;
    }));
  }

  double row_times(int i, const double* v) const {
    const int* outer = A_->outerIndexPtr();
    const int* column = A_->innerIndexPtr();
    const double* value = A_->valuePtr();
    double s = 0.0;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      s += value[p] * v[column[p]];
    return s;
  }

  // CG from the current x and r = b - A x; returns the number of iterations.
  int iterate(Eigen::VectorXd& x, double b_norm, int budget) {
    const double* inverse = inverse_scale_.empty() ? nullptr : inverse_scale_.data();
    const ClusterDeflation* deflation = deflation_.active() ? &deflation_ : nullptr;
    if (deflation)
      deflation->start(x.data(), r_.data());
    return team_cg(*A_, preconditioner_, inverse,
                   {x.data(), r_.data(), z_.data(), p_.data(), q_.data()},
                   settings_.tolerance * b_norm, budget, deflation);
  }

  LinearSolverSettings settings_;
  bool symmetrise_;
  const SparseMatrix* A_ = nullptr; // the caller's matrix, own_, or permuted_
  SparseMatrix own_;                // a copy, or diag(e) A
  SparseMatrix permuted_;           // P A P^T (more than one thread)
  std::vector<int> order_;          // row at of permuted_ is row order_[at] of A; empty: A itself
  std::vector<double> scale_;       // e_i in the order of A_, empty when A is solved as given
  std::vector<int> component_;      // the component of row i of A_ (with scale_)
  Eigen::VectorXd permuted_b_, permuted_x_;
  RowSymmetrisation symmetrisation_;
  std::vector<double> inverse_scale_; // 1 / e_i in the order of A_, empty when A is solved as given
  Eigen::VectorXd rhs_;
  BlockIncompleteCholesky preconditioner_;
  ClusterDeflation deflation_;
  int threads_ = 1;
  Eigen::VectorXd r_, z_, p_, q_;
  std::vector<double> partial_;
  bool computed_ = false;
};

} // namespace

std::unique_ptr<LinearSolver> make_pcg_block_mic(const LinearSolverSettings& settings) {
  return std::make_unique<PcgBlockMic>(settings, false);
}

std::unique_ptr<LinearSolver> make_pcg_symmetrised_mic(const LinearSolverSettings& settings) {
  return std::make_unique<PcgBlockMic>(settings, true);
}

} // namespace mpslab
