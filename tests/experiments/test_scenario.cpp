// Scenario builders: tank layers cover the Laplacian radius, the column lattice, the soil pile and
// groups, and no overlaps at t = 0.
#include "experiments/src/config.hpp"
#include "experiments/src/particle_file.hpp"
#include "experiments/src/scenario.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <set>

using namespace mpslab;

namespace {

RunConfig seed_like(const std::string& model) {
  RunConfig c;
  c.geometry = {0.6, 0.4, 0.2, 0.3};
  c.particles.l0 = 0.005;
  c.soil.model = model;
  return c;
}

double min_gap(const ParticleCloud<2>& cloud, ParticleKind a, ParticleKind b) {
  double gap = 1e9;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    for (std::size_t j = 0; j < cloud.size(); ++j) {
      if (i == j || cloud.kind[i] != a || cloud.kind[j] != b)
        continue;
      if (a == ParticleKind::soil && b == ParticleKind::soil && cloud.group[i] >= 0 &&
          cloud.group[i] == cloud.group[j])
        continue;
      const double d = (cloud.position[i] - cloud.position[j]).norm() -
                       0.5 * (cloud.diameter[i] + cloud.diameter[j]);
      gap = std::min(gap, d);
    }
  return gap;
}

} // namespace

TEST_CASE("the tank's wall and dummy layers cover re_lap l0", "[scenario]") {
  GeometryConfig g{0.1, 0.1, 0.05, 0.05, 2};
  CHECK(wall_layer_count(g, 3.1) == 3);
  CHECK(wall_layer_count(g, 2.1) == 2);
  CHECK(wall_layer_count(g, 4.0) == 4);
  ParticleCloud<2> cloud;
  add_tank(cloud, tank_shape(Vec<2>(0.1, 0.1), g, 3.1), 0.01, 1000.0);
  // The deepest layer centre is 2.5 l0 behind the face: a fluid particle at l0/2 reaches 3.1 l0 -
  // 0.5 l0 = 2.6 l0.
  double deepest = 0;
  for (const auto& x : cloud.position)
    deepest = std::min(deepest, x.y());
  CHECK(deepest == Approx(-0.025));
  // Two wall layers (the default) and one dummy layer: the wall layers are the inner two at every
  // face.
  CHECK(cloud.count(ParticleKind::dummy) > 0);
  CHECK(cloud.count(ParticleKind::wall) > cloud.count(ParticleKind::dummy));
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::dummy) {
      const Vec<2>& x = cloud.position[i];
      CHECK((x.x() < -0.02 || x.x() > 0.12 || x.y() < -0.02));
    }
}

TEST_CASE("the water column starts at (l0/2, l0/2) on a square lattice", "[scenario]") {
  ParticleCloud<2> cloud;
  add_water_column(cloud, Vec<2>(0.2, 0.3), 0.005, 1000.0);
  CHECK(cloud.size() == 40 * 60);
  CHECK(cloud.position.front().x() == Approx(0.0025));
  CHECK(cloud.position.front().y() == Approx(0.0025));
}

TEST_CASE("Toyota & Kobayashi's pile: 30 grains or 30 groups of 19, no overlaps", "[scenario]") {
  const ParticleCloud<2> grains = build_scenario(seed_like("grains"));
  CHECK(grains.count(ParticleKind::soil) == 30);
  CHECK(min_gap(grains, ParticleKind::soil, ParticleKind::soil) >= 0.0);
  CHECK(min_gap(grains, ParticleKind::fluid, ParticleKind::soil) >= 0.0);
  CHECK(grains.count(ParticleKind::fluid) == 40 * 60);

  const ParticleCloud<2> groups = build_scenario(seed_like("groups"));
  CHECK(groups.count(ParticleKind::soil) == 570);
  std::set<int> ids(groups.group.begin(), groups.group.end());
  ids.erase(-1);
  CHECK(ids.size() == 30);
  CHECK(min_gap(groups, ParticleKind::soil, ParticleKind::soil) >= 0.0);
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (groups.kind[i] == ParticleKind::soil)
      CHECK(groups.position[i].y() - 0.0025 >= -1e-12);
}

TEST_CASE("a porous bed: neighbours soil.gap diameters apart, alternating rows staggered",
          "[scenario]") {
  SoilConfig bed;
  bed.rows = {4, 3, 4};
  bed.gap = 0.4;
  bed.centre_x = 0.3;
  const auto c = soil_pile_centres(bed);
  REQUIRE(c.size() == 11);
  const double pitch = bed.diameter * (1.4 + 1e-4);
  CHECK(c[1].x() - c[0].x() == Approx(pitch));     // along a row
  CHECK((c[4] - c[0]).norm() == Approx(pitch));    // to the row above: a triangular lattice
  CHECK(c[4].x() == Approx(c[0].x() + pitch / 2)); // staggered by half a pitch
  CHECK(c[0].y() == Approx(bed.diameter / 2).epsilon(1e-3)); // resting on the floor
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      CHECK((c[i] - c[j]).norm() >= pitch * (1 - 1e-9));
}

TEST_CASE("a 19-member group spans 2.5 cm corner to corner, flat side down", "[scenario]") {
  const auto q = rigid_group_offsets(0.025, 0.005);
  REQUIRE(q.size() == 19);
  double xmax = 0, ymin = 0;
  for (const auto& p : q) {
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
  }
  CHECK(2 * xmax + 0.005 == Approx(0.025));
  int bottom = 0;
  for (const auto& p : q)
    bottom += std::abs(p.y() - ymin) < 1e-12;
  CHECK(bottom == 3);
}

TEST_CASE("a group of members of a tenth of the grain: 73 members, every one inside the grain",
          "[scenario]") {
  const double D = 0.025, L = 0.0025;
  const auto q = rigid_group_offsets(D, L);
  CHECK(q.size() == 73);
  for (std::size_t i = 0; i < q.size(); ++i) {
    CHECK(q[i].norm() + L / 2 <= D / 2 * (1 + 1e-9));
    for (std::size_t j = i + 1; j < q.size(); ++j)
      CHECK((q[i] - q[j]).norm() >= L * (1 - 1e-9));
  }
  RunConfig c = seed_like("groups");
  c.particles.l0 = L;
  c.soil.member_diameter = L;
  const ParticleCloud<2> cloud = build_scenario(c);
  CHECK(cloud.count(ParticleKind::soil) == 30 * 73);
  CHECK(min_gap(cloud, ParticleKind::soil, ParticleKind::wall) >=
        -1e-12); // the bottom row on the floor
  CHECK(min_gap(cloud, ParticleKind::soil, ParticleKind::soil) >= 0.0);
  CHECK(min_gap(cloud, ParticleKind::fluid, ParticleKind::soil) >= 0.0);
}

TEST_CASE("particle files round-trip and bad rows name the line", "[scenario]") {
  const std::string path = std::string(MPSLAB_BINARY_DIR) + "/test_particles.csv";
  ParticleCloud<2> cloud;
  cloud.add(ParticleKind::fluid, 0.005, 1000, Vec<2>(0.1, 0.2), Vec<2>(0.5, -0.5));
  cloud.add(ParticleKind::soil, 0.025, 2650, Vec<2>(0.3, 0.0125), Vec<2>::Zero(), 0);
  write_particle_file(path, cloud);
  const auto back = read_particle_file(path);
  REQUIRE(back.size() == 2);
  CHECK(back.velocity[0].x() == 0.5);
  CHECK(back.group[1] == 0);
  {
    std::ofstream bad(path);
    bad << "kind,diameter,density,x,y,u,v,group\nfluid,0.005,1000,0.1,0.2,0,0,-1\nfluid,0.005,1000,"
           "nan,0.2,0,0,-1\n";
  }
  CHECK_THROWS_WITH(read_particle_file(path), Catch::Contains(":3:") && Catch::Contains("'x'"));
  {
    std::ofstream bad(path);
    bad << "kind,diameter,density,x,y,u,v,group\ngas,0.005,1000,0.1,0.2,0,0,-1\n";
  }
  CHECK_THROWS_WITH(read_particle_file(path), Catch::Contains(":2:") && Catch::Contains("kind"));
  std::remove(path.c_str());
}
