// The MPS step in 3-D against the same step in 2-D: a block of still water in a walled box builds
// the hydrostatic pressure rho g (H - y) and stays at rest, in a square tank (2-D) and in a cubic
// one (3-D) of the same water depth, with the same classic policies (the 3-D reference values, the
// 3-D lattice order of the PPE rows and the z walls all take part); and the 3-D escape and wall
// checks see the side walls z = 0 and z = depth.
#include "methods/mps_step.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

using namespace mpslab;

namespace {

constexpr double l0 = 0.01;
constexpr int width = 8;       // inner width (and depth) in l0
constexpr int water_rows = 8;  // water depth in l0
constexpr int tank_rows = 12;  // wall height in l0
constexpr double rho = 1000.0; // water
constexpr double g = 9.81;

// The lattice site with integer coordinates c (c[1] vertical) behind how many layers of the tank's
// faces it lies: 0 inside the tank, 1 the wall row, 2-3 the dummy rows behind it.
template <int D>
int layer_behind_faces(const std::array<int, D>& c) {
  int layer = c[1] < 0 ? -c[1] : 0;
  for (int a = 0; a < D; ++a)
    if (a != 1)
      layer = std::max({layer, -c[a], c[a] - (width - 1)});
  return layer;
}

// Still water width^(D-1) x water_rows in a tank with one wall layer and two dummy layers on the
// floor and every side.
template <int D>
ParticleCloud<D> still_water_box() {
  ParticleCloud<D> cloud;
  std::array<int, D> low, high, c;
  low.fill(-3);
  high.fill(width + 3);
  high[1] = tank_rows;
  c = low;
  while (true) {
    const int layer = layer_behind_faces<D>(c);
    Vec<D> x;
    for (int a = 0; a < D; ++a)
      x[a] = (c[a] + 0.5) * l0;
    if (layer == 1)
      cloud.add(ParticleKind::wall, l0, rho, x);
    else if (layer > 1)
      cloud.add(ParticleKind::dummy, l0, rho, x);
    else if (c[1] < water_rows)
      cloud.add(ParticleKind::fluid, l0, rho, x);
    int a = 0;
    for (; a < D && ++c[a] == high[a]; ++a)
      c[a] = low[a];
    if (a == D)
      break;
  }
  return cloud;
}

MpsSettings classic_settings(int dimension) {
  MpsSettings s;
  s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
  s.solver.name = "pcg_block_mic";
  s.tank =
      TankBounds{width * l0, tank_rows * l0, 3 * l0, 2 * l0, dimension == 3 ? width * l0 : 0.0};
  return s;
}

struct StillWater {
  double bottom_pressure = 0.0; // mean over the fluid of the lowest 3 rows and the last steps, Pa
  double top_pressure = 0.0;    // the same for the rows 4-6
  double fastest = 0.0;         // the largest fluid speed at the end, m/s
  std::size_t escaped = 0;
};

template <int D>
StillWater run_still_water(int steps, double dt) {
  ParticleCloud<D> cloud = still_water_box<D>();
  MpsStep<D> step(classic_settings(D), cloud);
  StillWater out;
  int samples = 0;
  for (int k = 0; k < steps; ++k) {
    const StepReport report = step.advance(cloud, dt, k, k * dt);
    REQUIRE(report.solve.converged);
    out.escaped += report.escaped;
    if (k < steps - steps / 4)
      continue;
    double bottom = 0.0, top = 0.0;
    int nb = 0, nt = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.kind[i] != ParticleKind::fluid)
        continue;
      const double y = cloud.position[i].y();
      if (y < 3 * l0)
        bottom += cloud.pressure[i], ++nb;
      else if (y > 3 * l0 && y < 6 * l0)
        top += cloud.pressure[i], ++nt;
    }
    out.bottom_pressure += bottom / nb;
    out.top_pressure += top / nt;
    ++samples;
  }
  out.bottom_pressure /= samples;
  out.top_pressure /= samples;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::fluid)
      out.fastest = std::max(out.fastest, cloud.velocity[i].norm());
  return out;
}

} // namespace

TEST_CASE("still water in a 3-D box is hydrostatic as in 2-D", "[mps_step][3d]") {
  // Hydrostatic means over the rows: the lowest three at depth 6.5 l0, rows 4-6 at 3.5 l0.
  // Measured: 2-D +9.8 % / -7.2 %, 3-D +1.0 % / -6.6 %.
  const double bottom = rho * g * 6.5 * l0, top = rho * g * 3.5 * l0;
  const StillWater two = run_still_water<2>(200, 5e-4);
  const StillWater three = run_still_water<3>(200, 5e-4);
  INFO("2-D bottom " << two.bottom_pressure << " Pa, top " << two.top_pressure << " Pa, fastest "
                     << two.fastest << " m/s");
  INFO("3-D bottom " << three.bottom_pressure << " Pa, top " << three.top_pressure
                     << " Pa, fastest " << three.fastest << " m/s");
  for (const StillWater& w : {two, three}) {
    CHECK(w.escaped == 0);
    CHECK(w.bottom_pressure == Approx(bottom).epsilon(0.15));
    CHECK(w.top_pressure == Approx(top).epsilon(0.15));
    CHECK(w.fastest < 0.1); // the classic density source's still-water noise (2-D: 0.08 m/s)
  }
}

TEST_CASE("the 3-D step removes a particle that leaves over a side wall in z", "[mps_step][3d]") {
  ParticleCloud<3> cloud = still_water_box<3>();
  // Above the wall top, beyond the side wall z = depth: it has left the tank.
  cloud.add(ParticleKind::fluid, l0, rho, Vec<3>(4 * l0, (tank_rows + 0.5) * l0, (width + 1) * l0),
            Vec<3>(0.0, 0.0, 1.0));
  const std::size_t before = cloud.size();
  MpsStep<3> step(classic_settings(3), cloud);
  const StepReport report = step.advance(cloud, 5e-4, 0, 0.0);
  CHECK(report.escaped == 1);
  CHECK(cloud.size() == before - 1);
  CHECK(step.hydrodynamic_acceleration().size() == cloud.size());
}

TEST_CASE("a fluid particle inside a z side wall is a step fault", "[mps_step][3d]") {
  ParticleCloud<3> cloud = still_water_box<3>();
  // 1.2 l0 behind the inner face z = 0 (between the wall row and the first dummy row), between
  // the x walls and below the wall top.
  cloud.add(ParticleKind::fluid, l0, rho, Vec<3>(4.5 * l0, 5.5 * l0, -1.2 * l0));
  MpsStep<3> step(classic_settings(3), cloud);
  CHECK_THROWS_AS(step.advance(cloud, 5e-4, 0, 0.0), StepFault);
}
