// The textbook collision model (methods/collision.hpp): two approaching fluid particles closer than
// 0.5 l0 exchange momentum along their line of centres with restitution 0.2 (momentum conserved),
// receding ones are left alone, and a fluid particle approaching a 5 l0 grain collides from the
// grain's own distance d_c = 3 l0 - (1 - alpha_c_soil) l0 on (2.5 l0 by default, 2.9 l0 at 0.9,
// which keeps fluid out of the pore of three touching grains) while the grain is not changed; a
// fluid particle falling midway between two wall particles slips through their layer at the
// default alpha_c_wall = 0.5 and is stopped above it.
#include "methods/collision.hpp"
#include "operators/policies.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;

namespace {

constexpr double l0 = 0.005;

NeighbourList<2> pairs_of(const ParticleCloud<2>& cloud) {
  NeighbourList<2> list;
  build_neighbour_list<AveragedRadius, LengthRatioWeight>(cloud, NeighbourParams{2.1, 3.1, l0},
                                                          list);
  return list;
}

} // namespace

TEST_CASE("collision: two fluid particles closer than 0.5 l0 bounce with e = 0.2",
          "[mps_step][collision]") {
  for (const double sign : {1.0, -1.0}) { // approaching, then receding
    ParticleCloud<2> cloud;
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.0, 0.0), Vec<2>(sign * 1.0, 0.0));
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.4 * l0, 0.0), Vec<2>(-sign * 1.0, 0.0));
    const auto list = pairs_of(cloud);
    const std::size_t hits = TextbookCollision{}.apply(cloud, list, 1e-4);
    if (sign > 0) {
      CHECK(hits == 2);
      CHECK(cloud.velocity[1].x() - cloud.velocity[0].x() == Approx(0.2 * 2.0));
      CHECK((cloud.velocity[0] + cloud.velocity[1]).norm() == Approx(0.0).margin(1e-12));
    } else {
      CHECK(hits == 0);
      CHECK(cloud.velocity[0].x() == -1.0);
    }
  }
}

TEST_CASE("collision: a fluid particle and a grain collide from alpha_c_soil's distance",
          "[mps_step][collision]") {
  for (const double alpha_soil : {0.5, 0.9}) {
    ParticleCloud<2> cloud;
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.0, 0.0), Vec<2>(1.0, 0.0));
    cloud.add(ParticleKind::soil, 5.0 * l0, 2650.0, Vec<2>(2.7 * l0, 0.0));
    const auto list = pairs_of(cloud);
    TextbookCollision collision;
    collision.alpha_c_soil = alpha_soil;
    const std::size_t hits = collision.apply(cloud, list, 1e-4);
    INFO("alpha_c_soil = " << alpha_soil);
    CHECK(cloud.velocity[1].norm() == 0.0); // the grain belongs to DEM
    if (alpha_soil < 0.6) {
      CHECK(hits == 0);
      CHECK(cloud.velocity[0].x() == 1.0);
    } else {
      CHECK(hits == 1);
      CHECK(cloud.velocity[0].x() == Approx(-0.2)); // infinite mass, e = 0.2
    }
  }
}

TEST_CASE("collision: a fluid particle falling midway between two wall particles",
          "[mps_step][collision]") {
  // Wall particles at x = -0.5 l0 and +0.5 l0 of one layer (y = 0); the fluid particle comes down
  // the midline from y = l0 and is never nearer to them than 0.5 l0 (level with the layer).
  for (const double alpha_wall : {0.5, 0.8}) {
    TextbookCollision collision;
    collision.alpha_c_wall = alpha_wall;
    INFO("alpha_c_wall = " << alpha_wall);
    std::size_t hits = 0;
    ParticleCloud<2> cloud;
    cloud.add(ParticleKind::wall, l0, 1000.0, Vec<2>(-0.5 * l0, 0.0));
    cloud.add(ParticleKind::wall, l0, 1000.0, Vec<2>(0.5 * l0, 0.0));
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.0, 1.0 * l0), Vec<2>(0.0, -1.0));
    const double dt = 0.05 * l0; // 0.05 l0 per step at 1 m/s
    for (int step = 0; step < 40 && cloud.position[2].y() > -0.6 * l0; ++step) {
      const auto list = pairs_of(cloud);
      hits += collision.apply(cloud, list, dt);
      cloud.position[2] += dt * cloud.velocity[2];
    }
    if (alpha_wall < 0.51) {
      CHECK(hits == 0);
      CHECK(cloud.position[2].y() < -0.5 * l0); // through the layer
    } else {
      CHECK(hits > 0);
      CHECK(cloud.velocity[2].y() > 0.0); // bounced
      CHECK(cloud.position[2].y() >
            0.3 * l0); // above the layer: sqrt(0.8^2 - 0.5^2) = 0.62 l0 at contact
    }
  }
}
