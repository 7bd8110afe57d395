// CHOLMOD supernodal Cholesky A = L L^T (Chen, Davis, Hager & Rajamanickam 2008, ACM TOMS 35(3)),
// SuiteSparse 5.12 through Eigen's CholmodSupport, for the symmetric positive definite classic PPE.
// The fill-reducing ordering is CHOLMOD's default choice (AMD, or METIS/NESDIS when they give less
// fill); describe() reports the one used. A matrix declared general is refused at compute().
#include "linear_solvers/backends.hpp"
#include "linear_solvers/solver_support.hpp"

#include <Eigen/CholmodSupport>

namespace mpslab {
namespace {

using ColumnMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

std::string ordering_name(int ordering) {
  switch (ordering) {
  case CHOLMOD_NATURAL:
    return "natural";
  case CHOLMOD_GIVEN:
    return "given";
  case CHOLMOD_AMD:
    return "AMD";
  case CHOLMOD_METIS:
    return "METIS";
  case CHOLMOD_NESDIS:
    return "NESDIS";
  case CHOLMOD_COLAMD:
    return "COLAMD";
  case CHOLMOD_POSTORDERED:
    return "postordered";
  default:
    return "unknown";
  }
}

class Cholmod final : public LinearSolver {
public:
  explicit Cholmod(const LinearSolverSettings& settings) : settings_(settings) {}

  void compute(const SparseMatrix& A, MatrixSymmetry symmetry) override {
    detail::require_square(A, name());
    detail::require_symmetric(symmetry, name(), "Cholesky factorises symmetric matrices only");
    computed_ = false;
    A_ = A;
    A_column_ = A; // Eigen keeps a reference: our own column-major copy, the lower triangle is read
    factors_.compute(A_column_);
    if (factors_.info() != Eigen::Success)
      throw std::runtime_error("cholmod: factorisation failed (matrix not positive definite?)");
    const cholmod_common& common = factors_.cholmod();
    ordering_ = ordering_name(common.method[common.selected].ordering);
    factor_nonzeros_ = common.lnz;
    computed_ = true;
  }

  SolveResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    detail::require_computed(computed_, A_.rows(), b, name());
    return detail::solve_direct_to_true_residual(factors_, A_, b, x, settings_.tolerance);
  }

  std::string name() const override { return "cholmod"; }

  std::string describe() const override {
    std::string text = "CHOLMOD supernodal LL^T (SuiteSparse, via Eigen CholmodSupport)";
    if (computed_)
      text += ", ordering " + ordering_ + ", nnz(L) " + detail::format_double(factor_nonzeros_);
    return text + ", up to " + std::to_string(detail::max_refinement_steps) +
           " refinement steps while ||b-Ax||/||b|| > " + detail::format_double(settings_.tolerance);
  }

private:
  LinearSolverSettings settings_;
  SparseMatrix A_;
  ColumnMatrix A_column_;
  Eigen::CholmodSupernodalLLT<ColumnMatrix, Eigen::Lower> factors_;
  std::string ordering_;
  double factor_nonzeros_ = 0.0;
  bool computed_ = false;
};

} // namespace

std::unique_ptr<LinearSolver> make_cholmod(const LinearSolverSettings& settings) {
  return std::make_unique<Cholmod>(settings);
}

} // namespace mpslab
