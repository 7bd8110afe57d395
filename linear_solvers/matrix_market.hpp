// Matrix Market exchange format (Boisvert, Pozo & Remington 1996,
// https://math.nist.gov/MatrixMarket/formats.html): a PPE system written here opens in outside
// tools (scipy.io.mmread, PETSc, Julia), and systems dumped by the MPS step are read back by the
// tests and the solver-comparison experiment.
//
//   matrix: "coordinate real general" (or "symmetric" on reading: the lower triangle is mirrored),
//   1-based vector: "array real general", one value per line
// The symmetry written in the header is the *declared* MatrixSymmetry: write_matrix_market never
// drops entries, it writes "symmetric" only as a comment line "% mpslab symmetry: symmetric" so the
// matrix stays complete.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <string>

namespace mpslab {

struct MatrixMarketSystem {
  SparseMatrix A;
  MatrixSymmetry symmetry = MatrixSymmetry::general;
};

// Throws std::runtime_error naming the file if it cannot be written.
void write_matrix_market(const std::string& path, const SparseMatrix& A,
                         MatrixSymmetry symmetry = MatrixSymmetry::general);
void write_matrix_market_vector(const std::string& path, const Eigen::VectorXd& v);

// Throws std::runtime_error naming the file and line on a malformed file.
MatrixMarketSystem read_matrix_market(const std::string& path);
Eigen::VectorXd read_matrix_market_vector(const std::string& path);

} // namespace mpslab
