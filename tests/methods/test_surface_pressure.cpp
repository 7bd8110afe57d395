// Where the free surface holds p = 0 (methods/surface_pressure.hpp): under `interface` the top row
// of a resting tank is an unknown whose PPE row the pressure rho g (H_eff - y) satisfies exactly
// (H_eff half a spacing above the top centres), and a resting column's pressure follows that
// hydrostatic line; under `particle` it follows the line half a spacing lower.
#include "methods/mps_step.hpp"
#include "tests/methods/walled_tank.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mpslab;

namespace {

constexpr double l0 = 0.01, rho = 1000.0, g = 9.81;
constexpr double top = 9.5 * l0; // centres of the top fluid row (walled_tank.hpp, 10 rows)

// The walled tank of walled_tank.hpp with water only (its one soil particle made fluid).
ParticleCloud<2> water_tank() {
  ParticleCloud<2> cloud = test::walled_tank_with_soil_particle(l0, 12, 5);
  cloud.kind.back() = ParticleKind::fluid;
  cloud.density.back() = rho;
  return cloud;
}

MpsSettings settings_with(const SurfacePressurePolicy& surface) {
  MpsSettings s;
  s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
  s.constraint = DivergenceConstraint{};
  s.surface_pressure = surface;
  s.solver.name = "umfpack";
  s.tank = TankBounds{20 * l0, 12 * l0, 3 * l0, 2 * l0};
  return s;
}

// The top-row fluid particles more than re_lap from the side walls' dummy layers.
bool top_row_inside(const ParticleCloud<2>& cloud, std::size_t i) {
  const Vec<2>& x = cloud.position[i];
  return cloud.kind[i] == ParticleKind::fluid && std::abs(x.y() - top) < 0.25 * l0 &&
         x.x() > 3 * l0 && x.x() < 17 * l0;
}

// The height where the resting column's pressure vanishes, p_i / (rho g) + y_i averaged over the
// lower half of the water away from the side walls. (The rows within re_lap of the surface miss
// the neighbours above them, a Laplacian deficiency both surface policies share; it lifts the
// column's pressure by 0.1-0.2 l0 under either, so the check is on the lower half and its bound,
// l0 / 4, is half of the l0 / 2 that tells the two policies apart.)
double zero_pressure_height(const ParticleCloud<2>& cloud) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec<2>& x = cloud.position[i];
    if (cloud.kind[i] != ParticleKind::fluid || x.y() > 5 * l0 || x.x() < 3 * l0 || x.x() > 17 * l0)
      continue;
    sum += cloud.pressure[i] / (rho * g) + x.y();
    ++count;
  }
  return sum / count;
}

} // namespace

TEST_CASE("interface surface: the top row's PPE row holds the hydrostatic line through H_eff",
          "[surface_pressure]") {
  ParticleCloud<2> cloud = water_tank();
  MpsStep step(settings_with(InterfaceSurfacePressure{}), cloud);
  step.advance(cloud, 1e-5, 0, 0.0);
  const PpeSystem& system = step.last_system();
  const double h_eff = top + 0.5 * l0;
  Eigen::VectorXd p_line(system.A.rows());
  for (int row = 0; row < system.A.rows(); ++row)
    p_line[row] = rho * g * (h_eff - cloud.position[system.particle_of[row]].y());
  const Eigen::VectorXd residual = system.A * p_line - system.b;
  int checked = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!top_row_inside(cloud, i))
      continue;
    REQUIRE(step.surface()[i]);
    const int row = system.row_of[i];
    REQUIRE(row >= 0);           // an unknown, not a p = 0 node
    CHECK(system.b[row] == 0.0); // u* = g dt everywhere here: no velocity divergence
    // The ghost term m_i / d_i > 0: every counted neighbour is an unknown here, so without it the
    // diagonal would equal the off-diagonal sum.
    double off = 0.0, diag = 0.0;
    for (SparseMatrix::InnerIterator it(system.A, row); it; ++it)
      (it.col() == row ? diag : off) += it.col() == row ? it.value() : std::abs(it.value());
    CHECK(diag > off);
    // The hydrostatic line satisfies the row to round-off of the (dt^2 g)-moved positions.
    CHECK(std::abs(residual[row]) < 1e-6 * diag * std::abs(p_line[row]));
    ++checked;
  }
  CHECK(checked == 14);
}

TEST_CASE("a resting column's pressure vanishes at H_eff under interface and half a spacing lower "
          "under particle",
          "[surface_pressure]") {
  for (const bool interface : {false, true}) {
    ParticleCloud<2> cloud = water_tank();
    const SurfacePressurePolicy surface =
        interface ? SurfacePressurePolicy{InterfaceSurfacePressure{}}
                  : SurfacePressurePolicy{ParticleSurfacePressure{}};
    MpsStep step(settings_with(surface), cloud);
    step.advance(cloud, 1e-4, 0, 0.0);
    const double expected = interface ? top + 0.5 * l0 : top;
    INFO("interface " << interface << ": zero-pressure height " << zero_pressure_height(cloud) / l0
                      << " l0, expected " << expected / l0 << " l0");
    CHECK(std::abs(zero_pressure_height(cloud) - expected) < 0.25 * l0);
  }
}

TEST_CASE("interface surface: surface particles become unknowns except a solid face",
          "[surface_pressure]") {
  ParticleCloud<2> cloud = water_tank();
  MpsStep step(settings_with(InterfaceSurfacePressure{}), cloud);
  step.advance(cloud, 1e-5, 0, 0.0);
  const std::vector<char> surface = step.surface();
  std::vector<char> face(cloud.size(), 0);
  std::size_t faced = cloud.size();
  for (std::size_t i = 0; i < cloud.size() && faced == cloud.size(); ++i)
    if (surface[i] && cloud.kind[i] == ParticleKind::fluid)
      faced = i; // one surface particle taken as a solid face (soil_boundary.hpp)
  REQUIRE(faced < cloud.size());
  face[faced] = 1;
  PpeSystem at_particles, at_interface;
  number_ppe_unknowns(cloud, step.neighbours(), surface, face, false, at_particles);
  number_ppe_unknowns(cloud, step.neighbours(), surface, face, true, at_interface);
  int surface_count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!surface[i] || cloud.kind[i] == ParticleKind::dummy)
      continue;
    ++surface_count;
    CHECK(at_particles.row_of[i] == -1);
    CHECK((at_interface.row_of[i] >= 0) == (i != faced));
  }
  CHECK(surface_count > 20);
  CHECK(at_interface.particle_of.size() ==
        at_particles.particle_of.size() + static_cast<std::size_t>(surface_count) - 1);
}
