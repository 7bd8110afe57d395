// The MPS step on hand-made clouds: matrix symmetry follows the policy set, escaped particles leave
// every per-particle array aligned (the soil integrator reads one hydrodynamic acceleration per
// particle), soil is not moved by the MPS step, and the pressure solve of a resting column is
// hydrostatic-like (positive, growing with depth).
#include "methods/mps_step.hpp"
#include "tests/methods/walled_tank.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;

namespace {

// A water block in a tank, with one soil particle of fluid size (a group
// member) in the water at a lattice point. (A 2 l0 grain cut into the lattice here once made this
// test pass for a wrong reason: under the uniform radius its reference n0 is 0.2 against an actual
// 2.6, and that source alone pressurised the block.)
ParticleCloud<2> block_with_grain(double l0) {
  return test::walled_tank_with_soil_particle(l0, 12, 5);
}

MpsSettings settings_for(double l0) {
  MpsSettings s;
  s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
  s.solver.name = "umfpack";
  s.tank = TankBounds{20 * l0, 12 * l0, 3 * l0, 2 * l0};
  return s;
}

} // namespace

TEST_CASE("the PPE matrix is symmetric only for the classic policy set", "[mps_step]") {
  const double l0 = 0.01;
  const ParticleCloud<2> cloud = block_with_grain(l0);
  MpsSettings s = settings_for(l0);
  CHECK(MpsStep(s, cloud).symmetry() == MatrixSymmetry::symmetric);
  s.operators.weight = LengthRatioWeight{};
  CHECK(MpsStep(s, cloud).symmetry() == MatrixSymmetry::general);
  s = settings_for(l0);
  s.ppe_density = PerRowDensity{};
  CHECK(MpsStep(s, cloud).symmetry() == MatrixSymmetry::general);
}

TEST_CASE("a step keeps soil in place and solves a positive pressure", "[mps_step]") {
  const double l0 = 0.01;
  ParticleCloud<2> cloud = block_with_grain(l0);
  MpsStep step(settings_for(l0), cloud);
  const std::size_t grain = cloud.size() - 1;
  const Vec<2> before = cloud.position[grain];
  const StepReport r = step.advance(cloud, 1e-3, 0, 0.0);
  CHECK(r.solve.converged);
  CHECK(r.unknowns > 100);
  CHECK(cloud.position[grain] == before);
  CHECK(cloud.velocity[grain].norm() == 0.0);
  // The grain's hydrodynamic acceleration: gravity less the pressure (buoyancy) push, so between -g
  // and 0.
  const Vec<2> a = step.hydrodynamic_acceleration()[grain];
  CHECK(a.y() < 0.0);
  CHECK(a.y() > -9.81 * 1.5);
  double deep = 0, shallow = 0;
  int nd = 0, ns = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != ParticleKind::fluid)
      continue;
    if (cloud.position[i].y() < 3 * l0)
      deep += cloud.pressure[i], ++nd;
    if (cloud.position[i].y() > 7 * l0)
      shallow += cloud.pressure[i], ++ns;
  }
  CHECK(deep / nd > shallow / ns);
}

TEST_CASE("an escaped particle leaves every per-particle array aligned", "[mps_step]") {
  const double l0 = 0.01;
  ParticleCloud<2> cloud = block_with_grain(l0);
  cloud.add(ParticleKind::fluid, l0, 1000, Vec<2>(10 * l0, 14.5 * l0),
            Vec<2>(0.0, 50.0)); // flying out of the top
  MpsStep step(settings_for(l0), cloud);
  const StepReport r = step.advance(cloud, 1e-3, 0, 0.0);
  CHECK(r.escaped == 1);
  CHECK(step.hydrodynamic_acceleration().size() == cloud.size());
  CHECK(step.reference().n0.size() == cloud.size());
  CHECK(cloud.kind.back() ==
        ParticleKind::soil); // the grain is still there, its acceleration at the same index
  CHECK(step.hydrodynamic_acceleration().back().y() < 0.0);
}

TEST_CASE("walls: a dent is no fault, a particle behind the first layer is, over the top escapes",
          "[mps_step]") {
  const double l0 = 0.01; // tank 20 l0 x 12 l0 (settings_for)
  // One fluid particle alone (no pressure, no wall particles): only the tank bounds decide.
  auto one_step = [&](const Vec<2>& x) {
    ParticleCloud<2> cloud;
    cloud.add(ParticleKind::fluid, l0, 1000, x);
    MpsStep step(settings_for(l0), cloud);
    return step.advance(cloud, 1e-4, 0, 0.0);
  };
  // Centre 0.7 l0 past the right wall's inner face: a dent in the first wall layer.
  CHECK(one_step(Vec<2>(20.7 * l0, 8 * l0)).escaped == 0);
  // 1.2 l0 past it: behind the first layer.
  CHECK_THROWS_AS(one_step(Vec<2>(21.2 * l0, 8 * l0)), StepFault);
  CHECK_THROWS_AS(one_step(Vec<2>(-1.2 * l0, 8 * l0)), StepFault);
  // Above the top of the right wall, beyond its inner face: left the tank over the wall.
  CHECK(one_step(Vec<2>(20.5 * l0, 12.2 * l0)).escaped == 1);
  // Above the top but inside the tank: still in the tank.
  CHECK(one_step(Vec<2>(19.5 * l0, 12.2 * l0)).escaped == 0);
}
