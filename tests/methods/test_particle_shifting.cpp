// Particle shifting (methods/particle_shifting.hpp): on a perfect lattice nothing moves; a fluid
// particle pushed towards a neighbour is shifted back, away from it; a surface particle keeps only
// the tangential part of its shift; walls and soil never move; the cap holds.
#include "methods/particle_shifting.hpp"
#include "operators/policies.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;

namespace {

constexpr double l0 = 0.005;

// A block of (2 m + 1)^2 particles of diameter l0 on the square lattice, centre at the origin;
// the outer two rings are walls, so the inner particles have a full neighbourhood.
ParticleCloud<2> lattice(int m) {
  ParticleCloud<2> cloud;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j) {
      const bool outer = std::abs(i) > m - 2 || std::abs(j) > m - 2;
      cloud.add(outer ? ParticleKind::wall : ParticleKind::fluid, l0, 1000.0,
                Vec<2>(i * l0, j * l0));
    }
  return cloud;
}

std::size_t index_of(const ParticleCloud<2>& cloud, Vec<2> x) {
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if ((cloud.position[i] - x).norm() < 1e-12)
      return i;
  FAIL("no particle at the point");
  return 0;
}

struct Shifted {
  ParticleCloud<2> before, after;
};

Shifted shift(ParticleCloud<2> cloud, const std::vector<char>& surface,
              const FickianShifting& policy) {
  const NeighbourParams params{2.1, 3.1, l0};
  const ReferenceValues ref = reference_values<UniformRadius, NoWeightScaling, 2>(cloud, params);
  NeighbourList<2> list;
  build_neighbour_list<UniformRadius, NoWeightScaling>(cloud, params, list);
  Shifted s{cloud, cloud};
  policy.apply(s.after, list, ref, surface, l0);
  return s;
}

} // namespace

TEST_CASE("shifting: a perfect lattice does not move", "[mps_step][shifting]") {
  const ParticleCloud<2> cloud = lattice(5);
  const auto s = shift(cloud, std::vector<char>(cloud.size(), 0), FickianShifting{});
  for (std::size_t i = 0; i < cloud.size(); ++i)
    CHECK((s.after.position[i] - s.before.position[i]).norm() < 1e-15);
}

TEST_CASE("shifting: a particle pushed towards a neighbour moves back", "[mps_step][shifting]") {
  ParticleCloud<2> cloud = lattice(5);
  const std::size_t i = index_of(cloud, Vec<2>(0.0, 0.0));
  cloud.position[i] = Vec<2>(0.2 * l0, 0.05 * l0);
  FickianShifting policy;
  policy.max_shift = 1.0; // no cap here
  const auto s = shift(cloud, std::vector<char>(cloud.size(), 0), policy);
  const Vec<2> dr = s.after.position[i] - s.before.position[i];
  // Back towards the lattice point: against the displacement, in both components.
  CHECK(dr.x() < 0.0);
  CHECK(dr.y() < 0.0);
  // dr = -A l0^2 grad C with |grad C| of order (displacement / l0) / l0: a fraction of A l0.
  CHECK(dr.norm() > 0.01 * policy.coefficient * l0);
  CHECK(dr.norm() < 10.0 * policy.coefficient * l0);
  // Its neighbour on the right is pushed away (to +x), the wall is not moved.
  const std::size_t right = index_of(cloud, Vec<2>(l0, 0.0));
  CHECK(s.after.position[right].x() > s.before.position[right].x());
  for (std::size_t k = 0; k < cloud.size(); ++k)
    if (cloud.kind[k] == ParticleKind::wall)
      CHECK(s.after.position[k] == s.before.position[k]);
}

TEST_CASE("shifting: a surface particle moves only along the surface", "[mps_step][shifting]") {
  // A fluid half-plane: the top row y = 0 is the surface; one of its particles is displaced
  // sideways, so its shift has a tangential part (back) and a normal part (up, out of the water,
  // where the concentration is lower) that is removed.
  ParticleCloud<2> cloud;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 0; ++j)
      cloud.add(std::abs(i) > 4 || j < -4 ? ParticleKind::wall : ParticleKind::fluid, l0, 1000.0,
                Vec<2>(i * l0, j * l0));
  const std::size_t i = index_of(cloud, Vec<2>(0.0, 0.0));
  cloud.position[i].x() = 0.2 * l0;
  std::vector<char> surface(cloud.size(), 0);
  for (std::size_t k = 0; k < cloud.size(); ++k)
    surface[k] = cloud.position[k].y() > -1e-12;
  FickianShifting policy;
  policy.max_shift = 1.0;
  const auto s = shift(cloud, surface, policy);
  const Vec<2> dr = s.after.position[i] - s.before.position[i];
  CHECK(dr.x() < 0.0); // back along the surface
  // Without the surface flags the concentration deficit above the water lifts the particle out of
  // it; with them the normal part is removed.
  const auto free = shift(cloud, std::vector<char>(cloud.size(), 0), policy);
  const Vec<2> dr_free = free.after.position[i] - free.before.position[i];
  CHECK(dr_free.y() > 0.0);
  CHECK(std::abs(dr.y()) < 0.2 * dr_free.y());
}

TEST_CASE("shifting: soil never moves and the cap holds", "[mps_step][shifting]") {
  ParticleCloud<2> cloud = lattice(5);
  const std::size_t i = index_of(cloud, Vec<2>(0.0, 0.0));
  const std::size_t g = index_of(cloud, Vec<2>(l0, 0.0));
  cloud.kind[g] = ParticleKind::soil;
  cloud.position[i].x() = 0.45 * l0; // very close to the soil particle
  FickianShifting policy;
  policy.coefficient = 0.5;
  policy.max_shift = 0.05;
  const auto s = shift(cloud, std::vector<char>(cloud.size(), 0), policy);
  CHECK(s.after.position[g] == s.before.position[g]);
  const Vec<2> dr = s.after.position[i] - s.before.position[i];
  CHECK(dr.norm() == Approx(0.05 * l0).epsilon(1e-12)); // capped
  CHECK(dr.x() < 0.0);
}
