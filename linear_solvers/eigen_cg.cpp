// Eigen's preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad 2003, "Iterative
// Methods for Sparse Linear Systems", alg. 9.1) for the symmetric positive definite classic PPE,
// with two preconditioners:
//   eigen_cg_jacobi  diagonal (Jacobi) scaling
//   eigen_cg_ic      Eigen's IncompleteCholesky: Lin & More (1999) with AMD ordering and diagonal
//   shifts
// CG needs a symmetric matrix: a matrix declared general is refused at compute(). Stopping test:
// the true relative residual ||b - Ax|| / ||b|| (solver_support.hpp).
#include "linear_solvers/backends.hpp"
#include "linear_solvers/solver_support.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace mpslab {
namespace {

template <class Preconditioner>
class EigenConjugateGradient final : public LinearSolver {
public:
  EigenConjugateGradient(const LinearSolverSettings& settings, std::string name,
                         std::string preconditioner)
      : settings_(settings), name_(std::move(name)), preconditioner_(std::move(preconditioner)) {
    solver_.setTolerance(settings.tolerance);
  }

  void compute(const SparseMatrix& A, MatrixSymmetry symmetry) override {
    detail::require_square(A, name_);
    detail::require_symmetric(symmetry, name_, "conjugate gradients needs a symmetric matrix");
    computed_ = false;
    A_ = A; // Eigen keeps a reference to the matrix: hold our own copy
    solver_.compute(A_);
    if (solver_.info() != Eigen::Success)
      throw std::runtime_error(name_ + ": preconditioner set-up failed (" + preconditioner_ +
                               "); is the matrix positive definite?");
    computed_ = true;
  }

  SolveResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    detail::require_computed(computed_, A_.rows(), b, name_);
    return detail::solve_to_true_residual(solver_, A_, b, x, settings_.tolerance,
                                          settings_.max_iterations);
  }

  std::string name() const override { return name_; }

  std::string describe() const override {
    return "Eigen ConjugateGradient (full symmetric matrix), preconditioner " + preconditioner_ +
           ", stop at true ||b-Ax||/||b|| <= " + detail::format_double(settings_.tolerance) +
           ", max " + std::to_string(settings_.max_iterations) + " iterations, up to " +
           std::to_string(detail::max_true_residual_restarts) + " restarts on the true residual";
  }

private:
  using Solver =
      Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner>;
  LinearSolverSettings settings_;
  std::string name_;
  std::string preconditioner_;
  SparseMatrix A_;
  Solver solver_;
  bool computed_ = false;
};

} // namespace

std::unique_ptr<LinearSolver> make_eigen_cg_jacobi(const LinearSolverSettings& settings) {
  return std::make_unique<EigenConjugateGradient<Eigen::DiagonalPreconditioner<double>>>(
      settings, "eigen_cg_jacobi", "Jacobi (diagonal)");
}

std::unique_ptr<LinearSolver> make_eigen_cg_ic(const LinearSolverSettings& settings) {
  return std::make_unique<EigenConjugateGradient<
      Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>>(
      settings, "eigen_cg_ic",
      "IncompleteCholesky (Lin & More 1999, AMD ordering, initial shift 1e-3)");
}

} // namespace mpslab
