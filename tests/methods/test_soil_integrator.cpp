// The soil integrator as the MPS-DEM coupling uses it: sub-steps per MPS step, bodies in cloud
// order, the per-body records of soil.csv (hydrodynamic and mean contact load), the cloud written
// back, and the dry settling before release (behind a dam's gate).
#include "methods/hex_cluster.hpp"
#include "methods/soil_integrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, g = 9.81, W = 0.6;

} // namespace

TEST_CASE("an MPS step is split into equal sub-steps no longer than dt_dem", "[soil]") {
  ParticleCloud<2> cloud;
  cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.3, 0.2));
  cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.4, 0.2));
  SoilIntegrator soil(cloud, {}, W);
  const std::vector<Vec<2>> none(2, Vec<2>::Zero());
  soil.advance(cloud, none, 1e-3);
  const auto expected = static_cast<std::size_t>(std::ceil(1e-3 / soil.dt_dem()));
  CHECK(soil.substeps() == expected);
  CHECK(soil.last_substep() <= soil.dt_dem());
  CHECK(soil.last_substep() * expected == Approx(1e-3));
  CHECK(soil.time() == Approx(1e-3));
  soil.advance(cloud, none, 0.5 * soil.dt_dem());
  CHECK(soil.substeps() == expected + 1);
}

TEST_CASE("per-body records: a grain and a group resting on the floor", "[soil]") {
  ParticleCloud<2> cloud;
  cloud.add(ParticleKind::fluid, 0.005, 1000.0, Vec<2>(0.01, 0.3));
  add_hex_cluster(cloud, {Vec<2>(0.4, hex_cluster_half_height(0.005)), 0.005, 3500.0, 7});
  cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.2, 0.5 * L));
  cloud.add(ParticleKind::wall, 0.005, 1000.0, Vec<2>(-0.0025, 0.3));
  SoilIntegrator soil(cloud, {}, W);
  REQUIRE(soil.bodies().size() == 2);
  soil.settle(cloud, Vec<2>(0.0, -g), 0.3);
  std::vector<Vec<2>> acceleration(cloud.size(), Vec<2>(0.0, -g));
  acceleration.front() = acceleration.back() = Vec<2>(1e3, 1e3); // not soil: ignored
  soil.advance(cloud, acceleration, 1e-3);
  const auto records = soil.body_records();
  REQUIRE(records.size() == 2);
  const double grain_mass = rho * L * L, group_mass = 19.0 * 3500.0 * 0.005 * 0.005;
  // Bodies in the order of their first member: the group (particles 1-19), then the grain (20).
  CHECK(records[0].id == 0);
  CHECK(records[0].group == 7);
  CHECK(records[1].group == -1);
  CHECK(records[1].x == Approx(0.2));
  CHECK(records[1].y == Approx(0.5 * L).epsilon(1e-3));
  CHECK(records[0].hydrodynamic_force.y() == Approx(-group_mass * g));
  CHECK(records[1].hydrodynamic_force.y() == Approx(-grain_mass * g));
  CHECK(records[0].contact_force.y() == Approx(group_mass * g).epsilon(1e-3));
  CHECK(records[1].contact_force.y() == Approx(grain_mass * g).epsilon(1e-3));
  CHECK(std::abs(records[0].contact_torque) < 1e-6 * group_mass * g * 0.0125);
  CHECK(std::abs(records[1].u) < 1e-6);
  CHECK(std::abs(records[0].angle) < 1e-6);
  CHECK(soil.kinetic_energy() < 1e-12);
  CHECK(soil.contact_count() == 3 + 1); // the group's bottom row of 3 and the grain on the floor
  // The cloud carries the soil state, other particles are untouched.
  CHECK(cloud.position[20].x() == records[1].x);
  CHECK(cloud.position.front() == Vec<2>(0.01, 0.3));
  CHECK(cloud.velocity.back() == Vec<2>::Zero());
}

TEST_CASE("the dry settling behind a gate keeps a grain out of the water column's place",
          "[soil]") {
  // A grain thrown left along the floor at 1 m/s: without the gate it passes x = 0.2 m in 0.3 s;
  // with the gate at 0.2 m it stops against it; afterwards the left wall is back at x = 0.
  auto thrown_grain = [] {
    ParticleCloud<2> cloud;
    cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.25, 0.5 * L));
    cloud.velocity[0] = Vec<2>(-1.0, 0.0);
    return cloud;
  };
  ParticleCloud<2> free_cloud = thrown_grain();
  SoilIntegrator free_soil(free_cloud, {}, W);
  free_soil.settle(free_cloud, Vec<2>(0.0, -g), 0.3);
  CHECK(free_cloud.position[0].x() < 0.2);

  ParticleCloud<2> gated_cloud = thrown_grain();
  SoilIntegrator gated_soil(gated_cloud, {}, W);
  gated_soil.settle(gated_cloud, Vec<2>(0.0, -g), 0.3, nullptr, 0.2);
  CHECK(gated_cloud.position[0].x() - 0.5 * L > 0.2 - 0.01 * L);
  const std::vector<Vec<2>> pushed_left(1, Vec<2>(-5.0, -g)); // the gate is gone after the settling
  for (int k = 0; k < 400; ++k)
    gated_soil.advance(gated_cloud, pushed_left, 1e-3);
  CHECK(gated_cloud.position[0].x() < 0.2);
}
