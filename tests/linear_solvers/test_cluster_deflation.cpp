// ClusterDeflation (cluster_deflation.hpp) on a synthetic dry pile of grains of 5 unit sizes
// (dry_pile_system.hpp): it finds the one cluster, the deflated CG needs fewer iterations to the
// same tolerance and reaches the same solution, pcg_symmetrised_mic uses it, and a matrix without
// large rows leaves it inactive.
#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/cluster_deflation.hpp"
#include "linear_solvers/row_symmetrisation.hpp"
#include "linear_solvers/team_cg.hpp"
#include "tests/linear_solvers/conformance.hpp"
#include "tests/linear_solvers/dry_pile_system.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;
using namespace mpslab::test;

namespace {

struct Scaled {
  SparseMatrix S;
  std::vector<double> e, inverse;
  Eigen::VectorXd rhs;
};

Scaled symmetrise(const DryPileSystem& system) {
  RowSymmetrisation symmetrisation;
  REQUIRE(symmetrisation.find(system.A));
  Scaled s{system.A, symmetrisation.scale(), {}, system.b};
  for (Eigen::Index i = 0; i < s.S.outerSize(); ++i) {
    const double e = s.e[static_cast<std::size_t>(i)];
    s.inverse.push_back(1.0 / e);
    s.rhs[i] *= e;
    for (int p = s.S.outerIndexPtr()[i]; p < s.S.outerIndexPtr()[i + 1]; ++p)
      s.S.valuePtr()[p] *= e;
  }
  return s;
}

// CG from x = 0 on S x = diag(e) b to ||b - A x|| <= 1e-8 ||b||, with or without the deflation.
int solve(const Scaled& s, const BlockIncompleteCholesky& M, const ClusterDeflation* deflation,
          double b_norm, Eigen::VectorXd& x) {
  const int n = static_cast<int>(s.S.rows());
  x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd r = s.rhs, z(n), p(n), q(n);
  if (deflation)
    deflation->start(x.data(), r.data());
  return team_cg(s.S, M, s.inverse.data(), {x.data(), r.data(), z.data(), p.data(), q.data()},
                 1e-8 * b_norm, 1000, deflation);
}

} // namespace

TEST_CASE("cluster deflation: a dry pile of grains costs fewer CG iterations, same solution",
          "[linear_solvers]") {
  const DryPileSystem system = make_dry_pile_system();
  REQUIRE(system.grains == 10);
  const Scaled s = symmetrise(system);
  BlockIncompleteCholesky M;
  M.factorise(s.S, 1, 0.95);
  ClusterDeflation deflation;
  deflation.build(s.S, s.e);
  // One cluster (the pile): the 10 grains and their neighbour rows (walls under the pile).
  CHECK(deflation.vectors() == 1);
  CHECK(deflation.support_rows() > system.grains);
  CHECK(deflation.support_rows() < system.A.rows() / 4);

  const double b_norm = system.b.norm();
  Eigen::VectorXd plain, deflated;
  const int before = solve(s, M, nullptr, b_norm, plain);
  const int after = solve(s, M, &deflation, b_norm, deflated);
  INFO("iterations plain " << before << ", deflated " << after);
  CHECK(relative_residual(system.A, system.b, plain) <= 1e-8);
  CHECK(relative_residual(system.A, system.b, deflated) <= 1e-8);
  CHECK(after < before);
  const Eigen::VectorXd reference = direct_reference(system.A, system.b);
  CHECK((deflated - reference).norm() / reference.norm() <= 1e-6);
  CHECK((deflated - plain).norm() / reference.norm() <= 1e-6);
}

TEST_CASE("pcg_symmetrised_mic deflates the pile and solves it to tolerance", "[linear_solvers]") {
  const DryPileSystem system = make_dry_pile_system();
  LinearSolverSettings settings;
  settings.name = "pcg_symmetrised_mic";
  auto solver = make_linear_solver(settings);
  solver->compute(system.A, MatrixSymmetry::general);
  CHECK(solver->describe().find("deflated on 1 large-particle cluster") != std::string::npos);
  Eigen::VectorXd x;
  const SolveResult result = solver->solve(system.b, x);
  CHECK(result.converged);
  CHECK(relative_residual(system.A, system.b, x) <= settings.tolerance);
  const Eigen::VectorXd reference = direct_reference(system.A, system.b);
  CHECK((x - reference).norm() / reference.norm() <= 1e-6);
  // Warm start from the solution: no iteration.
  CHECK(solver->solve(system.b, x).iterations == 0);
}

TEST_CASE("cluster deflation is inactive without large rows", "[linear_solvers]") {
  const DryPileSystem system = make_dry_pile_system(1.0); // "grains" of the water's size
  const Scaled s = symmetrise(system);
  ClusterDeflation deflation;
  deflation.build(s.S, s.e);
  CHECK_FALSE(deflation.active());
  CHECK(deflation.support_rows() == 0);
}

TEST_CASE("cluster deflation from RowSymmetrisation's components is the searched one",
          "[linear_solvers]") {
  const DryPileSystem system = make_dry_pile_system();
  RowSymmetrisation symmetrisation;
  REQUIRE(symmetrisation.find(system.A));
  const Scaled s = symmetrise(system);
  const auto& component = symmetrisation.component();
  REQUIRE(component.size() == static_cast<std::size_t>(system.A.rows()));
  ClusterDeflation searched, given;
  searched.build(s.S, s.e);
  given.build(s.S, s.e, component);
  REQUIRE(given.vectors() == searched.vectors());
  CHECK(given.support_rows() == searched.support_rows());
  Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(system.A.rows(), -1.0, 2.0), y = z;
  searched.project(z.data());
  given.project(y.data());
  CHECK((z - y).norm() == 0.0);
}

TEST_CASE("RowSymmetrisation labels each connected component", "[linear_solvers]") {
  // Two uncoupled 2 x 2 blocks, each symmetrisable: rows 0, 1 and rows 2, 3.
  SparseMatrix A(4, 4);
  std::vector<Eigen::Triplet<double, int>> entries{{0, 0, 2.0},  {0, 1, -1.0}, {1, 0, -2.0},
                                                   {1, 1, 4.0},  {2, 2, 3.0},  {2, 3, -1.0},
                                                   {3, 2, -0.5}, {3, 3, 1.0}};
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  RowSymmetrisation symmetrisation;
  REQUIRE(symmetrisation.find(A));
  CHECK(symmetrisation.component() == std::vector<int>{0, 0, 1, 1});
  const auto& e = symmetrisation.scale();
  CHECK(e[0] * -1.0 == Approx(e[1] * -2.0));
  CHECK(e[2] * -1.0 == Approx(e[3] * -0.5));
}
