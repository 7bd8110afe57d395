// Eigen's BiCGSTAB (van der Vorst 1992; Saad 2003, alg. 7.7) for general (non-symmetric, e.g. EMPS)
// PPE matrices, with two preconditioners:
//   eigen_bicgstab_jacobi  diagonal (Jacobi) scaling
//   eigen_bicgstab_ilut    Eigen's IncompleteLUT, Saad's dual-threshold ILUT (Saad 1994; Saad 2003,
//   sec. 10.4)
// Stopping test: the true relative residual ||b - Ax|| / ||b|| (solver_support.hpp).
#include "linear_solvers/backends.hpp"
#include "linear_solvers/solver_support.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <type_traits>

namespace mpslab {
namespace {

// ILUT(tau, p): entries below tau * ||row|| are dropped, each row of L and U keeps at most p * (nnz
// of the row of A).
constexpr double ilut_drop_tolerance = 1e-4;
constexpr int ilut_fill_factor = 10;

template <class Preconditioner>
class EigenBiCGSTAB final : public LinearSolver {
public:
  EigenBiCGSTAB(const LinearSolverSettings& settings, std::string name, std::string preconditioner)
      : settings_(settings), name_(std::move(name)), preconditioner_(std::move(preconditioner)) {
    solver_.setTolerance(settings.tolerance);
    if constexpr (std::is_same_v<Preconditioner, Eigen::IncompleteLUT<double, int>>) {
      solver_.preconditioner().setDroptol(ilut_drop_tolerance);
      solver_.preconditioner().setFillfactor(ilut_fill_factor);
    }
  }

  void compute(const SparseMatrix& A, MatrixSymmetry) override {
    detail::require_square(A, name_);
    computed_ = false;
    A_ = A; // Eigen keeps a reference to the matrix: hold our own copy
    solver_.compute(A_);
    if (solver_.info() != Eigen::Success)
      throw std::runtime_error(name_ + ": preconditioner set-up failed (" + preconditioner_ + ")");
    computed_ = true;
  }

  SolveResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    detail::require_computed(computed_, A_.rows(), b, name_);
    return detail::solve_to_true_residual(solver_, A_, b, x, settings_.tolerance,
                                          settings_.max_iterations);
  }

  std::string name() const override { return name_; }

  std::string describe() const override {
    return "Eigen BiCGSTAB, preconditioner " + preconditioner_ +
           ", stop at true ||b-Ax||/||b|| <= " + detail::format_double(settings_.tolerance) +
           ", max " + std::to_string(settings_.max_iterations) + " iterations, up to " +
           std::to_string(detail::max_true_residual_restarts) + " restarts on the true residual";
  }

private:
  LinearSolverSettings settings_;
  std::string name_;
  std::string preconditioner_;
  SparseMatrix A_;
  Eigen::BiCGSTAB<SparseMatrix, Preconditioner> solver_;
  bool computed_ = false;
};

} // namespace

std::unique_ptr<LinearSolver> make_eigen_bicgstab_jacobi(const LinearSolverSettings& settings) {
  return std::make_unique<EigenBiCGSTAB<Eigen::DiagonalPreconditioner<double>>>(
      settings, "eigen_bicgstab_jacobi", "Jacobi (diagonal)");
}

std::unique_ptr<LinearSolver> make_eigen_bicgstab_ilut(const LinearSolverSettings& settings) {
  return std::make_unique<EigenBiCGSTAB<Eigen::IncompleteLUT<double, int>>>(
      settings, "eigen_bicgstab_ilut",
      "IncompleteLUT (ILUT, drop tolerance " + detail::format_double(ilut_drop_tolerance) +
          ", fill factor " + std::to_string(ilut_fill_factor) + ")");
}

} // namespace mpslab
