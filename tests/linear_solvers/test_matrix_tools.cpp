// matrix_asymmetry sees the EMPS asymmetry (which lives in the values, not the pattern),
// relative_residual, and the Matrix Market round trip.
#include "linear_solvers/matrix_market.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace mpslab;
using namespace mpslab::test;

namespace {

SparseMatrix pattern_of(const SparseMatrix& A) {
  SparseMatrix pattern = A;
  for (int k = 0; k < pattern.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(pattern, k); it; ++it)
      it.valueRef() = 1.0;
  return pattern;
}

} // namespace

TEST_CASE("matrix_asymmetry: zero for the classic matrix, clearly positive for EMPS",
          "[linear_solvers]") {
  const auto classic = make_ppe_test_matrix(PpeKind::classic, 30, 24, 11);
  const auto emps = make_ppe_test_matrix(PpeKind::emps, 30, 24, 11, 0.0);
  CHECK(matrix_asymmetry(classic.A) == 0.0);
  CHECK(matrix_asymmetry(emps.A) > 0.05);
  // The EMPS pattern is symmetric (no Dirichlet rows here): a pattern check would call it
  // symmetric.
  const SparseMatrix pattern = pattern_of(emps.A);
  CHECK(matrix_asymmetry(pattern) == 0.0);
}

TEST_CASE("matrix_asymmetry of a hand-made matrix", "[linear_solvers]") {
  SparseMatrix A(2, 2);
  A.insert(0, 0) = 2.0;
  A.insert(0, 1) = -1.0;
  A.insert(1, 0) = -3.0;
  A.insert(1, 1) = 2.0;
  // A - A^T has entries 2 and -2: ||.||_F = sqrt(8); ||A||_F = sqrt(18).
  CHECK(matrix_asymmetry(A) == Approx(std::sqrt(8.0 / 18.0)));
  CHECK(matrix_asymmetry(SparseMatrix(3, 3)) == 0.0);
}

TEST_CASE("relative_residual", "[linear_solvers]") {
  SparseMatrix A(2, 2);
  A.insert(0, 0) = 2.0;
  A.insert(1, 1) = 4.0;
  const Eigen::Vector2d b(2.0, 0.0), x(1.0, 0.5);
  CHECK(relative_residual(A, b, x) == Approx(1.0)); // r = (0, -2), ||b|| = 2
  CHECK(relative_residual(A, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()) == 0.0);
}

TEST_CASE("Matrix Market round trip keeps values and the declared symmetry", "[linear_solvers]") {
  const auto dir = std::filesystem::temp_directory_path() / "mpslab_mm_test";
  std::filesystem::create_directories(dir);
  for (const auto kind : {PpeKind::classic, PpeKind::emps}) {
    const auto system = make_ppe_test_matrix(kind, 14, 12, 12);
    const auto path = (dir / "A.mtx").string();
    write_matrix_market(path, system.A, system.symmetry);
    const auto read = read_matrix_market(path);
    CHECK(read.symmetry == system.symmetry);
    REQUIRE(read.A.rows() == system.A.rows());
    CHECK((read.A - system.A).norm() == 0.0);
    const Eigen::VectorXd v = random_vector(static_cast<int>(system.A.rows()), 13);
    write_matrix_market_vector((dir / "b.mtx").string(), v);
    CHECK((read_matrix_market_vector((dir / "b.mtx").string()) - v).norm() == 0.0);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("Matrix Market: a symmetric-format file is mirrored; errors name file and line",
          "[linear_solvers]") {
  const auto dir = std::filesystem::temp_directory_path() / "mpslab_mm_test2";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "s.mtx").string();
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(
        "%%MatrixMarket matrix coordinate real symmetric\n% comment\n2 2 3\n1 1 4\n2 1 -1\n2 2 3\n",
        f);
    std::fclose(f);
  }
  const auto read = read_matrix_market(path);
  CHECK(read.symmetry == MatrixSymmetry::symmetric);
  CHECK(read.A.coeff(0, 1) == -1.0);
  CHECK(read.A.coeff(1, 0) == -1.0);
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 4\n3 1 -1\n", f);
    std::fclose(f);
  }
  CHECK_THROWS_WITH(read_matrix_market(path),
                    Catch::Contains("s.mtx:4") && Catch::Contains("range"));
  CHECK_THROWS_WITH(read_matrix_market((dir / "missing.mtx").string()),
                    Catch::Contains("missing.mtx"));
  std::filesystem::remove_all(dir);
}
