// UMFPACK unsymmetric-pattern multifrontal LU (Davis 2004, ACM TOMS 30(2)), SuiteSparse 5.12
// through Eigen's UmfPackSupport, for any non-singular PPE matrix (classic or EMPS). describe()
// reports the strategy and ordering UMFPACK chose.
#include "linear_solvers/backends.hpp"
#include "linear_solvers/solver_support.hpp"

#include <Eigen/UmfPackSupport>

namespace mpslab {
namespace {

using ColumnMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// Eigen keeps UMFPACK's Info array protected; this reads the two entries describe() reports.
class UmfPackWithInfo : public Eigen::UmfPackLU<ColumnMatrix> {
public:
  double umfpack_info(int entry) const { return m_umfpackInfo[entry]; }
};

std::string strategy_name(double strategy) {
  switch (static_cast<int>(strategy)) {
  case UMFPACK_STRATEGY_SYMMETRIC:
    return "symmetric";
  case UMFPACK_STRATEGY_UNSYMMETRIC:
    return "unsymmetric";
  default:
    return "auto";
  }
}

std::string ordering_name(double ordering) {
  switch (static_cast<int>(ordering)) {
  case UMFPACK_ORDERING_AMD:
    return "AMD";
  case UMFPACK_ORDERING_CHOLMOD:
    return "CHOLMOD";
  case UMFPACK_ORDERING_METIS:
    return "METIS";
  case UMFPACK_ORDERING_BEST:
    return "best";
  case UMFPACK_ORDERING_NONE:
    return "none";
  default:
    return "COLAMD";
  }
}

class UmfPack final : public LinearSolver {
public:
  explicit UmfPack(const LinearSolverSettings& settings) : settings_(settings) {}

  void compute(const SparseMatrix& A, MatrixSymmetry) override {
    detail::require_square(A, name());
    computed_ = false;
    A_ = A;
    A_column_ = A; // Eigen keeps a reference: our own column-major copy
    factors_.compute(A_column_);
    if (factors_.info() != Eigen::Success)
      throw std::runtime_error("umfpack: LU factorisation failed (singular matrix?)");
    strategy_ = strategy_name(factors_.umfpack_info(UMFPACK_STRATEGY_USED));
    ordering_ = ordering_name(factors_.umfpack_info(UMFPACK_ORDERING_USED));
    computed_ = true;
  }

  SolveResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    detail::require_computed(computed_, A_.rows(), b, name());
    return detail::solve_direct_to_true_residual(factors_, A_, b, x, settings_.tolerance);
  }

  std::string name() const override { return "umfpack"; }

  std::string describe() const override {
    std::string text = "UMFPACK multifrontal LU (SuiteSparse, via Eigen UmfPackSupport)";
    if (computed_)
      text += ", strategy " + strategy_ + ", ordering " + ordering_;
    return text + ", up to " + std::to_string(detail::max_refinement_steps) +
           " refinement steps while ||b-Ax||/||b|| > " + detail::format_double(settings_.tolerance);
  }

private:
  LinearSolverSettings settings_;
  SparseMatrix A_;
  ColumnMatrix A_column_;
  UmfPackWithInfo factors_;
  std::string strategy_;
  std::string ordering_;
  bool computed_ = false;
};

} // namespace

std::unique_ptr<LinearSolver> make_umfpack(const LinearSolverSettings& settings) {
  return std::make_unique<UmfPack>(settings);
}

} // namespace mpslab
