// The petsc backend with the KSP/PC combinations a PPE study uses, set from the settings'
// petsc_options: each either refuses (symmetric-only methods on an EMPS matrix) or passes the
// conformance check; describe() reports what actually ran; two solvers in one process keep their
// own options.
#include "tests/linear_solvers/conformance.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;
using namespace mpslab::test;

namespace {

struct OptionSet {
  const char* options;
  const char* described; // must appear in describe()
  bool symmetric_only;
};

LinearSolverSettings petsc_settings(const std::string& options, double tolerance = 1e-8) {
  LinearSolverSettings settings;
  settings.name = "petsc";
  settings.tolerance = tolerance;
  settings.petsc_options = {options};
  return settings;
}

} // namespace

TEST_CASE("petsc: conformance over KSP/PC option sets", "[linear_solvers][petsc]") {
  const auto set = GENERATE(
      OptionSet{"-ppe_ksp_type cg -ppe_pc_type jacobi", "KSP cg, PC jacobi", true},
      OptionSet{"-ppe_ksp_type cg -ppe_pc_type icc", "KSP cg, PC icc", true},
      OptionSet{"-ppe_ksp_type cg -ppe_pc_type gamg", "KSP cg, PC gamg", true},
      OptionSet{"-ppe_ksp_type cg -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg",
                "KSP cg, PC hypre boomeramg", true},
      OptionSet{"-ppe_ksp_type gmres -ppe_pc_type ilu", "KSP gmres(30), PC ilu", false},
      OptionSet{"-ppe_ksp_type bcgs -ppe_pc_type ilu", "KSP bcgs, PC ilu", false},
      OptionSet{"-ppe_ksp_type gmres -ppe_pc_type gamg", "KSP gmres(30), PC gamg", false},
      OptionSet{"-ppe_ksp_type bcgs -ppe_pc_type hypre", "KSP bcgs, PC hypre boomeramg", false},
      OptionSet{"-ppe_ksp_type preonly -ppe_pc_type lu", "KSP preonly, PC lu", false});
  const auto kind = GENERATE(PpeKind::classic, PpeKind::emps);
  const auto system = make_ppe_test_matrix(kind, 36, 28, 21);
  const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), 22);
  const double kappa = condition_number(system.A);
  INFO(set.options << " on the " << (kind == PpeKind::classic ? "classic" : "emps") << " matrix");
  const auto settings = petsc_settings(set.options);
  check_conformance(settings, system.A, system.symmetry, b, kappa,
                    set.symmetric_only && kind == PpeKind::emps);
  if (!(set.symmetric_only && kind == PpeKind::emps)) {
    auto solver = make_linear_solver(settings);
    solver->compute(system.A, system.symmetry);
    const std::string description = solver->describe();
    CHECK_THAT(description, Catch::Contains(set.described) && Catch::Contains("1 rank"));
    const bool preonly = std::string(set.options).find("preonly") != std::string::npos;
    CHECK_THAT(description, Catch::Contains(preonly ? "norm NONE" : "norm UNPRECONDITIONED"));
  }
}

TEST_CASE("petsc: two solvers in one process keep their own options", "[linear_solvers][petsc]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 20, 16, 23);
  auto first = make_linear_solver(petsc_settings("-ppe_ksp_type cg -ppe_pc_type jacobi"));
  auto second = make_linear_solver(petsc_settings("-ppe_ksp_type bcgs -ppe_pc_type ilu"));
  first->compute(system.A, system.symmetry);
  second->compute(system.A, system.symmetry);
  CHECK_THAT(first->describe(), Catch::Contains("KSP cg, PC jacobi"));
  CHECK_THAT(second->describe(), Catch::Contains("KSP bcgs, PC ilu"));
  auto third =
      make_linear_solver(petsc_settings("")); // PETSc's defaults, untouched by the two above
  third->compute(system.A, system.symmetry);
  CHECK_THAT(third->describe(), Catch::Contains("KSP gmres(30)"));
}

TEST_CASE("petsc: options given as separate tokens, as a command line splits them",
          "[linear_solvers][petsc]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 20, 16, 26);
  LinearSolverSettings settings;
  settings.name = "petsc";
  settings.petsc_options = {"-ppe_ksp_type",   "cg", "-ppe_pc_type", "jacobi",
                            "-ppe_ksp_max_it", "77"};
  auto solver = make_linear_solver(settings);
  solver->compute(system.A, system.symmetry);
  CHECK_THAT(solver->describe(),
             Catch::Contains("KSP cg, PC jacobi") && Catch::Contains("max 77 "));
}

TEST_CASE("petsc: a solver recomputed on a new matrix of another size", "[linear_solvers][petsc]") {
  auto solver = make_linear_solver(petsc_settings("-ppe_ksp_type bcgs -ppe_pc_type ilu"));
  for (const int nx : {20, 31, 12}) {
    const auto system = make_ppe_test_matrix(PpeKind::emps, nx, nx - 3, 24);
    const Eigen::VectorXd b = random_vector(static_cast<int>(system.A.rows()), 25);
    solver->compute(system.A, system.symmetry);
    Eigen::VectorXd x;
    const auto result = solver->solve(b, x);
    CHECK(result.converged);
    CHECK(relative_residual(system.A, b, x) <= 1e-8);
  }
}
