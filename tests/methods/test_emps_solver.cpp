// The EMPS pressure matrix of a real step with grains of 5 l0 in water (averaged radius,
// length-ratio weight, instantaneous Laplacian, divergence constraint): not symmetric, but
// diag(L_i^2) A is (linear_solvers/row_symmetrisation.hpp), so pcg_symmetrised_mic solves it and
// gives the pressure and the motion BiCGSTAB-ILUT gives.
#include "linear_solvers/row_symmetrisation.hpp"
#include "methods/mps_step.hpp"
#include "tests/methods/walled_tank.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace mpslab;

namespace {

constexpr double l0 = 0.005;

// Water 10 l0 deep in the walled tank of walled_tank.hpp, on the floor a pile of grains of 5 l0
// (rows of 4 and 3, touching) in place of the fluid particles they cover.
ParticleCloud<2> tank_with_grains() {
  const ParticleCloud<2> tank = test::walled_tank_with_soil_particle(l0, 14, 9);
  std::vector<Vec<2>> grains;
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < 4 - r; ++i)
      grains.emplace_back((0.5 + 5.0 * (i + 0.5 * r) + 2.5) * l0,
                          (2.5 + 0.5 * std::sqrt(75.0) * r) * l0);
  ParticleCloud<2> cloud;
  for (std::size_t i = 0; i < tank.size(); ++i) {
    bool covered = false;
    for (const auto& g : grains)
      covered =
          covered || (tank.kind[i] != ParticleKind::wall && tank.kind[i] != ParticleKind::dummy &&
                      (tank.position[i] - g).norm() < 2.5 * l0);
    if (!covered)
      cloud.add(tank.kind[i], tank.diameter[i], tank.density[i], tank.position[i]);
  }
  for (const auto& g : grains)
    cloud.add(ParticleKind::soil, 5 * l0, 2650, g);
  return cloud;
}

MpsSettings emps_settings(const std::string& solver) {
  return test::emps_tank_settings(l0, InstantaneousLaplacian{}, solver);
}

} // namespace

TEST_CASE("EMPS step with grains: pcg_symmetrised_mic matches BiCGSTAB-ILUT", "[mps_step]") {
  ParticleCloud<2> a = tank_with_grains(), b = a;
  MpsStep ilut(emps_settings("eigen_bicgstab_ilut"), a);
  MpsStep cg(emps_settings("pcg_symmetrised_mic"), b);
  for (int k = 0; k < 5; ++k) {
    INFO("step " << k);
    const StepReport ra = ilut.advance(a, 1e-3, k, 1e-3 * k);
    const StepReport rb = cg.advance(b, 1e-3, k, 1e-3 * k);
    REQUIRE(ra.solve.converged);
    REQUIRE(rb.solve.converged);
    if (k == 0) {
      // The matrix as the step assembled it: general, not symmetric, and row-scaled symmetric
      // with e_grain / e_fluid = (5 l0 / l0)^2.
      const PpeSystem& system = cg.last_system();
      REQUIRE(system.symmetry == MatrixSymmetry::general);
      // The lattice order the solver is told lists every row once.
      std::vector<int> listed = system.lattice_order;
      std::sort(listed.begin(), listed.end());
      REQUIRE(listed.size() == system.particle_of.size());
      for (std::size_t row = 0; row < listed.size(); ++row)
        CHECK(listed[row] == static_cast<int>(row));
      CHECK(matrix_asymmetry(system.A) > 1e-3);
      RowSymmetrisation symmetrisation;
      REQUIRE(symmetrisation.find(system.A));
      int grain = -1; // a grain that is an unknown
      for (std::size_t row = 0; row < system.particle_of.size(); ++row)
        if (b.diameter[static_cast<std::size_t>(system.particle_of[row])] > 2 * l0)
          grain = static_cast<int>(row);
      REQUIRE(grain >= 0);
      REQUIRE(b.diameter[static_cast<std::size_t>(system.particle_of[0])] == l0);
      const auto& e = symmetrisation.scale();
      CHECK(e[static_cast<std::size_t>(grain)] / e[0] == Approx(25.0).epsilon(1e-12));
    }
    // The solutions before the clamp to p >= 0 (pressures can be all negative in a step).
    const Eigen::VectorXd& xa = ilut.last_system().x;
    const Eigen::VectorXd& xb = cg.last_system().x;
    REQUIRE(xa.size() == xb.size());
    const double p_max = xa.lpNorm<Eigen::Infinity>();
    const double dp = (xa - xb).lpNorm<Eigen::Infinity>();
    REQUIRE(p_max > 0.0);
    CHECK(dp <= 1e-8 * p_max);
  }
  double dx = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    dx = std::max(dx, (a.position[i] - b.position[i]).norm());
  CHECK(dx <= 1e-9 * l0);
}
