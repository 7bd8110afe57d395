// Numeric matrix checks shared by every backend and the tests: the asymmetry ||A - A^T||_F /
// ||A||_F (the EMPS asymmetry is in the values, so a pattern check would miss it) and the true
// relative residual ||b - Ax|| / ||b||.
#include "linear_solvers/linear_solver.hpp"

#include <cmath>

namespace mpslab {

double matrix_asymmetry(const SparseMatrix& A) {
  const double norm = A.norm();
  if (norm == 0.0)
    return 0.0;
  const SparseMatrix transpose = A.transpose();
  const SparseMatrix difference = A - transpose;
  return difference.norm() / norm;
}

double relative_residual(const SparseMatrix& A, const Eigen::VectorXd& b,
                         const Eigen::VectorXd& x) {
  const Eigen::VectorXd r = b - A * x;
  const double b_norm = b.norm();
  if (b_norm == 0.0)
    return r.norm();
  return r.norm() / b_norm;
}

} // namespace mpslab
