// Every registered linear solver against the same PPE-like systems: classic (SPD with Dirichlet
// rows) and EMPS-like (non-symmetric values). A solver that needs symmetry must refuse the EMPS
// matrix.
#include "tests/linear_solvers/conformance.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;
using namespace mpslab::test;

namespace {

std::vector<std::string> registered_names() {
  std::vector<std::string> names;
  for (const auto& info : linear_solver_list())
    names.push_back(info.name);
  return names;
}

LinearSolverSettings settings_for(const std::string& name) {
  LinearSolverSettings settings;
  settings.name = name;
  return settings;
}

} // namespace

TEST_CASE("registry lists every backend once, each with a description", "[linear_solvers]") {
  const auto list = linear_solver_list();
  for (const char* name :
       {"eigen_cg_jacobi", "eigen_cg_ic", "eigen_bicgstab_jacobi", "eigen_bicgstab_ilut",
        "pcg_block_mic", "pcg_symmetrised_mic", "cholmod", "umfpack", "petsc"}) {
    INFO(name);
    CHECK(is_linear_solver(name));
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    CHECK_FALSE(list[i].description.empty());
    for (std::size_t j = i + 1; j < list.size(); ++j)
      CHECK(list[i].name != list[j].name);
  }
}

TEST_CASE("an unknown solver name is an error listing the valid names", "[linear_solvers]") {
  LinearSolverSettings settings;
  settings.name = "eigen_cg_magic";
  try {
    make_linear_solver(settings);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    CHECK(message.find("eigen_cg_magic") != std::string::npos);
    for (const auto& info : linear_solver_list())
      CHECK(message.find(info.name) != std::string::npos);
  }
}

TEST_CASE("conformance: every solver on classic and EMPS-like PPE matrices", "[linear_solvers]") {
  const auto kind = GENERATE(PpeKind::classic, PpeKind::emps);
  const unsigned long seed = GENERATE(1ul, 2ul);
  // Without Dirichlet rows the EMPS-like matrix is row-scaled symmetric (as the MPS step's PPE,
  // whose surface particles are no unknowns); with them it is not.
  const double dirichlet_fraction = GENERATE(0.1, 0.0);
  const auto system = make_ppe_test_matrix(kind, 36, 28, seed, dirichlet_fraction);
  INFO("matrix " << (kind == PpeKind::classic ? "classic" : "emps") << ", seed " << seed
                 << ", Dirichlet fraction " << dirichlet_fraction);
  REQUIRE(system.A.rows() > 400);
  const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), seed + 100);
  const double kappa = condition_number(system.A);
  const double tolerance = GENERATE(1e-8, 1e-11);
  for (const auto& name : registered_names()) {
    LinearSolverSettings settings;
    settings.name = name;
    settings.tolerance = tolerance;
    check_conformance(settings, system.A, system.symmetry, b, kappa);
  }
}

TEST_CASE("b = 0 gives x = 0 without a solve", "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 20, 16, 3);
  const Eigen::VectorXd b = Eigen::VectorXd::Zero(system.A.rows());
  for (const auto& name : registered_names()) {
    INFO(name);
    auto solver = make_linear_solver(settings_for(name));
    solver->compute(system.A, system.symmetry);
    Eigen::VectorXd x = Eigen::VectorXd::Constant(system.A.rows(), 7.0); // a stale guess
    const SolveResult result = solver->solve(b, x);
    CHECK(result.converged);
    CHECK(result.iterations == 0);
    CHECK(result.relative_residual == 0.0);
    CHECK(x.isZero(0.0));
  }
}

TEST_CASE("warm start: a converged solution as the guess needs no iteration", "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::emps, 24, 20, 4);
  const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), 5);
  for (const char* name : {"eigen_bicgstab_jacobi", "eigen_bicgstab_ilut", "petsc"}) {
    INFO(name);
    auto solver = make_linear_solver(settings_for(name));
    solver->compute(system.A, system.symmetry);
    Eigen::VectorXd x;
    const SolveResult first = solver->solve(b, x);
    REQUIRE(first.converged);
    CHECK(first.iterations > 0);
    const SolveResult second = solver->solve(b, x);
    CHECK(second.converged);
    CHECK(second.iterations == 0);
  }
}

TEST_CASE("non-convergence is reported, not thrown", "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 6);
  const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), 7);
  for (const char* name : {"eigen_cg_jacobi", "eigen_cg_ic", "eigen_bicgstab_jacobi",
                           "eigen_bicgstab_ilut", "petsc"}) {
    INFO(name);
    LinearSolverSettings settings = settings_for(name);
    settings.tolerance = 1e-12;
    settings.max_iterations = 2;
    auto solver = make_linear_solver(settings);
    solver->compute(system.A, system.symmetry);
    Eigen::VectorXd x;
    SolveResult result;
    REQUIRE_NOTHROW(result = solver->solve(b, x));
    CHECK_FALSE(result.converged);
    CHECK(result.iterations <= 2);
    CHECK(result.relative_residual > 1e-12);
    CHECK(result.relative_residual == Approx(relative_residual(system.A, b, x)).epsilon(1e-6));
  }
}

TEST_CASE("describe() names the method and the tolerance", "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 12, 10, 8);
  for (const auto& name : registered_names()) {
    INFO(name);
    LinearSolverSettings settings = settings_for(name);
    settings.tolerance = 3e-9;
    auto solver = make_linear_solver(settings);
    solver->compute(system.A, system.symmetry);
    CHECK(solver->describe().find("3e-09") != std::string::npos);
  }
}
