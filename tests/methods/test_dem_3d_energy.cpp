// e = 1, mu = 0 in 3-D (docs/method.md section 4): a few spheres bouncing in the tank (floor, both
// end walls and both side walls z = 0, z = depth) under gravity conserve kinetic + potential +
// spring energy, sum (M |V|^2 + L.omega) / 2 + M g y + k_n delta^2 / 2, to the integration error:
// within 0.1 % over 500 contacts at dt_dem = t_c/50 (the error goes as dt^2; at the default t_c/20
// it is about six times larger).
#include "methods/soil_integrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, g = 9.81, W = 0.12, depth = 0.1;

double total_energy(const dem::SoilIntegrator<3>& soil, const DemParameters& params) {
  double e = soil.kinetic_energy();
  for (const dem::RigidBody<3>& body : soil.bodies())
    e += body.mass * g * body.centre.y();
  for (const dem::DemContact<3>& c : soil.contacts().contacts()) {
    const double k =
        c.partner >= 0 ? params.soil_soil.normal_stiffness : params.soil_wall.normal_stiffness;
    e += 0.5 * k * c.overlap * c.overlap;
  }
  return e;
}

} // namespace

TEST_CASE("3-D: e = 1 and mu = 0 conserve the energy of spheres bouncing in a box",
          "[dem][dem3d][energy]") {
  DemParameters params;
  params.soil_soil.restitution = params.soil_wall.restitution = 1.0;
  params.soil_soil.friction = params.soil_wall.friction = 0.0;
  params.soil_soil.normal_stiffness = params.soil_wall.normal_stiffness = 1e6;
  params.dt_fraction = 1.0 / 50.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  ParticleCloud<3> cloud;
  for (int layer = 0; layer < 2; ++layer)
    for (int row = 0; row < 2; ++row)
      for (int col = 0; col < 2; ++col)
        cloud.add(ParticleKind::soil, L, rho,
                  Vec<3>(0.03 + 0.05 * col, 0.03 + 0.05 * layer, 0.03 + 0.04 * row),
                  Vec<3>(speed(rng), speed(rng), speed(rng)));
  dem::SoilIntegrator<3> soil(cloud, params, W, depth);
  const std::vector<Vec<3>> gravity(cloud.size(), Vec<3>(0.0, -g, 0.0));
  const double e0 = total_energy(soil, params);
  double worst = 0.0;
  int steps = 0;
  std::size_t side_wall_contacts = 0;
  while (soil.contacts_started() < 500 && steps < 100000) {
    soil.advance(cloud, gravity, 1e-3);
    ++steps;
    worst = std::max(worst, std::abs(total_energy(soil, params) / e0 - 1.0));
    for (const dem::DemContact<3>& c : soil.contacts().contacts())
      side_wall_contacts += c.partner == static_cast<long>(TankWall::front) ||
                            c.partner == static_cast<long>(TankWall::back);
  }
  const double drift = total_energy(soil, params) / e0 - 1.0;
  WARN("3-D energy over " << soil.contacts_started() << " contacts (" << soil.substeps()
                          << " sub-steps of " << soil.dt_dem() * 1e6 << " us, t_c/50): final drift "
                          << drift << ", worst " << worst);
  CHECK(soil.contacts_started() >= 500);
  CHECK(side_wall_contacts > 0);
  CHECK(std::abs(drift) < 1e-3);
  CHECK(worst < 1e-3);
  for (const Vec<3>& x : cloud.position) { // nobody left the box
    CHECK(x.x() > 0.0);
    CHECK(x.x() < W);
    CHECK(x.y() > 0.0);
    CHECK(x.z() > 0.0);
    CHECK(x.z() < depth);
  }
}
