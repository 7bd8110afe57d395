// Under mpirun -n 2: the petsc backend distributes the rows of the full matrix every rank gives it,
// solves across the ranks and returns the full solution on every rank. Checked on each rank against
// the serial direct solution
// (||x - x*|| / ||x*|| <= kappa_2(A) ||b - Ax|| / ||b||) and across ranks (bitwise identical
// solutions). Exit code 0 on success on every rank; any failure is printed with its rank.
#include "linear_solvers/linear_solver.hpp"
#include "linear_solvers/petsc_session.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <mpi.h>

#include <cstdio>
#include <string>

using namespace mpslab;

namespace {

int failures = 0;

void expect(bool condition, const std::string& what) {
  if (condition)
    return;
  ++failures;
  std::fprintf(stderr, "[rank %d] FAILED: %s\n", mpi_rank(), what.c_str());
}

Eigen::VectorXd serial_solution(const SparseMatrix& A, const Eigen::VectorXd& b) {
  const Eigen::SparseMatrix<double> column_major = A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(column_major);
  return lu.solve(b);
}

double condition_number(const SparseMatrix& A) {
  const Eigen::MatrixXd dense = A;
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(dense);
  return svd.singularValues()[0] / svd.singularValues()[svd.singularValues().size() - 1];
}

void check_distributed(const std::string& options, test::PpeKind kind) {
  const auto system = test::make_ppe_test_matrix(kind, 36, 28, 31);
  const Eigen::VectorXd b = test::random_vector(static_cast<int>(system.A.rows()), 32);
  const std::string label = options + (kind == test::PpeKind::classic ? " (classic)" : " (emps)");
  LinearSolverSettings settings;
  settings.name = "petsc";
  settings.petsc_options = {options};
  auto solver = make_linear_solver(settings);
  solver->compute(system.A, system.symmetry);
  expect(solver->describe().find("2 ranks") != std::string::npos,
         label + ": describe() " + solver->describe());
  Eigen::VectorXd x;
  const SolveResult result = solver->solve(b, x);
  const double residual = relative_residual(system.A, b, x);
  expect(result.converged, label + ": converged");
  expect(residual <= settings.tolerance, label + ": true residual " + std::to_string(residual));
  expect(std::abs(result.relative_residual - residual) <= 1e-6 * residual + 1e-15,
         label + ": reported residual matches the true one");
  const Eigen::VectorXd reference = serial_solution(system.A, b);
  const double error = (x - reference).norm() / reference.norm();
  static const double kappa_classic =
      condition_number(test::make_ppe_test_matrix(test::PpeKind::classic, 36, 28, 31).A);
  static const double kappa_emps =
      condition_number(test::make_ppe_test_matrix(test::PpeKind::emps, 36, 28, 31).A);
  const double kappa = kind == test::PpeKind::classic ? kappa_classic : kappa_emps;
  expect(error <= kappa * residual + 1e-14,
         label + ": error against the serial solution " + std::to_string(error));
  Eigen::VectorXd from_rank0 = x;
  MPI_Bcast(from_rank0.data(), static_cast<int>(from_rank0.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  expect(from_rank0 == x, label + ": every rank holds the same solution");
  // Warm start from the solution: no iteration (collective decision, identical on both ranks).
  const SolveResult again = solver->solve(b, x);
  expect(again.converged && (again.iterations == 0 || options.find("preonly") != std::string::npos),
         label + ": warm start from the solution");
}

} // namespace

int main(int argc, char** argv) {
  {
    const auto system = test::make_ppe_test_matrix(test::PpeKind::classic, 8, 8, 1);
    LinearSolverSettings settings;
    settings.name = "petsc";
    auto solver = make_linear_solver(settings);
    bool refused = false;
    try {
      solver->compute(system.A, system.symmetry);
    } catch (const std::logic_error& e) {
      refused = std::string(e.what()).find("PetscSession") != std::string::npos;
    }
    expect(refused, "without a PetscSession, compute() throws a logic_error naming PetscSession");
  }
  PetscSession session(argc, argv);
  expect(mpi_size() == 2, "run under mpirun -n 2, got " + std::to_string(mpi_size()) + " ranks");
  for (const char* options :
       {"", "-ppe_ksp_type gmres -ppe_pc_type bjacobi -ppe_sub_pc_type ilu",
        "-ppe_ksp_type bcgs -ppe_pc_type hypre", "-ppe_ksp_type gmres -ppe_pc_type gamg",
        "-ppe_ksp_type preonly -ppe_pc_type redundant"})
    for (const auto kind : {test::PpeKind::classic, test::PpeKind::emps})
      check_distributed(options, kind);
  for (const char* options :
       {"-ppe_ksp_type cg -ppe_pc_type jacobi", "-ppe_ksp_type cg -ppe_pc_type gamg",
        "-ppe_ksp_type cg -ppe_pc_type hypre"})
    check_distributed(options, test::PpeKind::classic);
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (mpi_rank() == 0)
    std::printf("%s: %d failure(s) over %d ranks\n", total ? "FAILED" : "passed", total,
                mpi_size());
  return total == 0 ? 0 : 1;
}
