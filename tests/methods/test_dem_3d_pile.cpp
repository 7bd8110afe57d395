// A pile of spheres in 3-D settles (docs/method.md section 4): 48 spheres of 2.5 cm dropped as a
// loose stack of three layers of 4 x 4 into a box 11 cm x 11 cm come to rest with e = 0.5,
// mu = 0.5 and rolling resistance mu_r = 0.1 (without it a sphere on the floor rolls on). At rest
// the largest overlap stays under 1 % of the diameter (the bottom contacts carry three spheres'
// weight: about 3 m g / k_n = 0.25 % at k_n = 2e4 N/m) and is at least the floor's m g / k_n
// under one sphere; the spheres have stopped and none has left the box.
#include "methods/soil_integrator.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, g = 9.81, W = 0.11, depth = 0.11;

} // namespace

TEST_CASE("3-D: a pile of spheres settles with overlaps under 1 %", "[dem][dem3d][pile]") {
  DemParameters params;
  params.soil_soil.normal_stiffness = params.soil_wall.normal_stiffness = 2e4;
  params.soil_soil.rolling_friction = params.soil_wall.rolling_friction = 0.1;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  ParticleCloud<3> cloud;
  for (int layer = 0; layer < 3; ++layer)
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col)
        cloud.add(ParticleKind::soil, L, rho,
                  Vec<3>(0.016 + 0.026 * col, 0.015 + 0.03 * layer, 0.016 + 0.026 * row),
                  Vec<3>(jitter(rng), jitter(rng), jitter(rng)));
  dem::SoilIntegrator<3> soil(cloud, params, W, depth);
  const std::vector<Vec<3>> gravity(cloud.size(), Vec<3>(0.0, -g, 0.0));
  for (int step = 0; step < 1500; ++step) // 1.5 s
    soil.advance(cloud, gravity, 1e-3);
  soil.reset_max_overlap();
  for (int step = 0; step < 200; ++step)
    soil.advance(cloud, gravity, 1e-3);
  const double m = rho * L * L * L;
  double fastest = 0.0;
  for (const Vec<3>& v : cloud.velocity)
    fastest = std::max(fastest, v.norm());
  WARN("3-D pile at rest: largest overlap "
       << 100 * soil.max_relative_overlap()
       << " % of L (m g / k_n = " << 100 * m * g / params.soil_wall.normal_stiffness / L << " %), "
       << soil.contact_count() << " contacts, fastest sphere " << fastest << " m/s");
  CHECK(soil.max_relative_overlap() < 0.01);
  CHECK(soil.max_relative_overlap() * L > m * g / params.soil_wall.normal_stiffness);
  CHECK(fastest < 1e-3);
  CHECK(soil.contact_count() > cloud.size()); // a pile, not a gas
  for (const Vec<3>& x : cloud.position) {
    CHECK(x.x() > 0.0);
    CHECK(x.x() < W);
    CHECK(x.y() > 0.0);
    CHECK(x.y() < 0.1);
    CHECK(x.z() > 0.0);
    CHECK(x.z() < depth);
  }
}
