// The soil-pressure policies (methods/soil_pressure.hpp): under pore_pressure a dry pile of grains
// resting on the floor gets no pressure from the PPE (its weight is DEM's), so its hydrodynamic
// acceleration is exactly gravity; under mixture the PPE holds the pile up like a fluid column
// (the kick at the release seen in the seed case). A grain under water still feels buoyancy under
// pore_pressure.
#include "methods/mps_step.hpp"
#include "methods/pore_water_rows.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/no_weight_scaling.hpp"
#include "operators/uniform_radius.hpp"
#include "tests/methods/walled_tank.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;

namespace {

constexpr double l0 = 0.005;

// A floor (one wall row, two dummy rows) and, on it, rows of touching soil particles of diameter
// d, hexagonally stacked (the bottom row has `bottom` particles).
ParticleCloud<2> dry_pile(double d, int bottom, int rows) {
  ParticleCloud<2> cloud;
  for (int j = -3; j < 0; ++j)
    for (int i = -3; i < 43; ++i)
      cloud.add(j == -1 ? ParticleKind::wall : ParticleKind::dummy, l0, 1000,
                Vec<2>((i + 0.5) * l0, (j + 0.5) * l0));
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < bottom - r; ++i)
      cloud.add(ParticleKind::soil, d, 2650,
                Vec<2>(5 * l0 + (i + 0.5 * r) * d, 0.5 * d + 0.5 * std::sqrt(3.0) * d * r));
  return cloud;
}

MpsSettings emps_settings() {
  MpsSettings s;
  s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
  s.operators.radius = AveragedRadius{};
  s.operators.weight = LengthRatioWeight{};
  s.constraint = DivergenceConstraint{};
  s.solver.name = "eigen_bicgstab_ilut"; // the dry floor rows are a block with a zero source
  s.tank = TankBounds{40 * l0, 40 * l0, 3 * l0, 2 * l0};
  return s;
}

double max_soil_deviation_from_gravity(const ParticleCloud<2>& cloud, const MpsStep<2>& step) {
  double worst = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::soil)
      worst = std::max(worst, (step.hydrodynamic_acceleration()[i] - Vec<2>(0.0, -9.81)).norm());
  return worst;
}

} // namespace

TEST_CASE("pore pressure: a dry pile on the floor feels gravity only", "[mps_step][soil]") {
  for (const bool classic : {false, true})
    for (const SoilPressurePolicy policy :
         {SoilPressurePolicy{PorePressureSoil{}}, SoilPressurePolicy{PoreHeadSoil{}}}) {
      // EMPS: grains of 5 l0; classic operators: soil of fluid size (group members).
      ParticleCloud<2> cloud = classic ? dry_pile(l0, 20, 6) : dry_pile(5 * l0, 6, 2);
      MpsSettings s = emps_settings();
      if (classic) {
        s.operators = OperatorPolicies{};
        s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
        s.constraint = DensityConstraint{};
        s.solver.name = "eigen_cg_ic";
      }
      s.soil_pressure = policy;
      MpsStep step(s, cloud);
      const StepReport r = step.advance(cloud, 1e-3, 0, 0.0);
      CHECK(r.solve.converged);
      CHECK(max_soil_deviation_from_gravity(cloud, step) < 1e-9);
    }
}

TEST_CASE("pore head: spray on a dry pile leaves the pile dry", "[mps_step][soil]") {
  // A drop of spray (one fluid particle, free surface) resting on a dry pile of fluid-size soil:
  // it is not interior water, so it wets nothing. The pile then feels gravity, up to the pressure
  // of the drop's own fall in the step, which raises the top row's n over its start-of-step value
  // (0.3 m/s2 under pore_pressure, 0.12 under pore_head); were the drop to wet the pile, its rows
  // would be pore water in head form, and the pile would be pushed at about g (10.3 m/s2).
  ParticleCloud<2> cloud = dry_pile(l0, 20, 6);
  const double top = 0.5 * l0 + 0.5 * std::sqrt(3.0) * l0 * 5;
  cloud.add(ParticleKind::fluid, l0, 1000, Vec<2>(12.5 * l0, top + l0));
  MpsSettings s = emps_settings();
  s.operators = OperatorPolicies{};
  s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
  s.constraint = DensityConstraint{};
  s.solver.name = "eigen_cg_ic";
  for (const SoilPressurePolicy policy :
       {SoilPressurePolicy{PorePressureSoil{}}, SoilPressurePolicy{PoreHeadSoil{}}}) {
    ParticleCloud<2> c = cloud;
    s.soil_pressure = policy;
    MpsStep step(s, c);
    const StepReport r = step.advance(c, 1e-3, 0, 0.0);
    CHECK(r.solve.converged);
    CHECK(max_soil_deviation_from_gravity(c, step) < 0.1 * 9.81);
  }
}

TEST_CASE("pore head: a cleared set with no free-surface row gets its flags back", "[soil]") {
  // Two blocks of 3 x 3 fluid particles far apart, every particle cleared of its surface flag;
  // in the second block one particle stays free surface (it was never cleared). The first block
  // then has no surface row in reach, a pure Neumann block: its flags come back. The second is
  // anchored by its surface particle and stays cleared.
  ParticleCloud<2> cloud;
  for (int block = 0; block < 2; ++block)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        cloud.add(ParticleKind::fluid, l0, 1000, Vec<2>((a + 20 * block) * l0, b * l0));
  NeighbourList<2> list;
  build_neighbour_list<UniformRadius, NoWeightScaling>(cloud, NeighbourParams{2.1, 3.1, l0}, list);
  std::vector<char> surface(cloud.size(), 0), cleared(cloud.size(), 1);
  surface[9] = 1; // the second block's first particle
  cleared[9] = 0;
  restore_unanchored_surface(cloud, list, cleared, surface);
  for (std::size_t i = 0; i < 9; ++i)
    CHECK(surface[i] == 1);
  for (std::size_t i = 10; i < 18; ++i)
    CHECK(surface[i] == 0);
}

TEST_CASE("mixture: the PPE holds a dry pile up (the release kick)", "[mps_step][soil]") {
  ParticleCloud<2> cloud = dry_pile(5 * l0, 6, 2);
  MpsSettings s = emps_settings();
  s.soil_pressure = MixtureSoil{};
  MpsStep step(s, cloud);
  step.advance(cloud, 1e-3, 0, 0.0);
  // The pressure opposes gravity on the bottom grains (0.19 m/s2 with these two rows; 22 kPa
  // under the four rows of the seed pile), against exactly nothing under pore_pressure.
  CHECK(max_soil_deviation_from_gravity(cloud, step) > 1e-3);
}

TEST_CASE("pore pressure: a soil particle in still water is buoyed up", "[mps_step][soil]") {
  // Water 10 l0 deep in a walled tank, one fluid-size soil particle at mid-depth on the lattice.
  ParticleCloud<2> cloud = test::walled_tank_with_soil_particle(l0, 14, 4);
  MpsSettings s = emps_settings();
  s.operators = OperatorPolicies{};
  s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
  s.solver.name = "eigen_cg_ic";
  s.tank = TankBounds{20 * l0, 14 * l0, 3 * l0, 2 * l0};
  MpsStep step(s, cloud);
  // 0.3 s of settling water around the fixed particle, then the mean acceleration over 0.1 s.
  Vec<2> mean = Vec<2>::Zero();
  for (int k = 0; k < 400; ++k) {
    step.advance(cloud, 1e-3, k, 1e-3 * k);
    if (k >= 300)
      mean += step.hydrodynamic_acceleration().back() / 100.0;
  }
  // Archimedes: a = -g (1 - rho_w / rho_s) = -6.11 m/s2 in the continuum. The classic gradient
  // (p_j - p_min) is not consistent: on this 10 l0 tank it gives about -3.8 m/s2 (buoyancy 60 %
  // too strong) and a sideways -1.5 m/s2 from the pressure noise. What is required: the particle
  // is buoyed up by at least half of Archimedes and still sinks.
  const double archimedes = 9.81 * 1000.0 / 2650.0;
  WARN("mean hydrodynamic acceleration " << mean.transpose() << " m/s2 (Archimedes: 0 "
                                         << -9.81 + archimedes << ")");
  CHECK(mean.y() > -9.81 + 0.5 * archimedes);
  CHECK(mean.y() < 0.0);
}
