// The covered-area free-surface test (operators/area_covered_surface.hpp) against Toyota &
// Kobayashi's area test on the three arrangements that broke the seed case: a grain inside water
// (neither may flag the grain's fluid neighbours), fluid facing a dry grain across an air gap (the
// facing column is surface), and a dry pile of grains (its top grain is surface).
#include "operator_fixtures.hpp"

#include "operators/free_surface.hpp"
#include "operators/number_density.hpp"
#include "operators/policies.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace mpslab;
using namespace mpslab::testing;

namespace {

constexpr double l0 = 0.01;
const NeighbourParams params{2.1, 3.1, l0};

template <class Surface>
std::vector<char> surface_of(const ParticleCloud<2>& cloud) {
  const Prepared<AveragedRadius, LengthRatioWeight, 2> lists(cloud, params);
  std::vector<double> n(cloud.size());
  number_density(lists.list, n);
  std::vector<char> surface(cloud.size());
  detect_free_surface(Surface{}, cloud, lists.list, lists.ref, n, surface);
  return surface;
}

} // namespace

TEST_CASE("covered lattice points of a particle: 1 for l0, 25 for a 5 l0 grain", "[free_surface]") {
  const Vec<2> far(100.0 * l0, 0.0);
  CHECK(covered_lattice_weight<2>(far, l0, l0, 2.1 * l0).second == 1);
  CHECK(covered_lattice_weight<2>(far, 5.0 * l0, l0, 2.1 * l0).second == 25);
  CHECK(covered_lattice_weight<3>(Vec<3>(1.0, 0.0, 0.0), l0, l0, 2.1 * l0).second == 1);
  // A lattice point at distance 1 l0 from i: weight R / r - 1 = 1.1.
  const auto [w, count] = covered_lattice_weight<2>(Vec<2>(l0, 0.0), l0, l0, 2.1 * l0);
  CHECK(count == 1);
  CHECK(w == Approx(1.1));
}

TEST_CASE("the 2-D covered lattice sum is the odometer's bit for bit", "[free_surface]") {
  // Offsets on a grid of l0 / 8 steps out to beyond the reach (every row and column cut), which
  // puts range limits exactly on lattice points; grains of 1.6-10 l0; radii of 1.05-6.3 l0 (fluid
  // seeing a grain, a grain seeing a grain).
  int compared = 0, weighed = 0;
  for (const double L : {1.6 * l0, 2.5 * l0, 5.0 * l0, 10.0 * l0})
    for (const double R : {1.05 * l0, 2.1 * l0, 6.3 * l0})
      for (int ix = -72; ix <= 72; ++ix)
        for (int iy = -72; iy <= 72; iy += 3) {
          const Vec<2> r(ix * l0 / 8.0, iy * l0 / 8.0);
          const auto fast = covered_lattice_weight<2>(r, L, l0, R);
          const auto odometer = covered_lattice_weight_odometer<2>(r, L, l0, R);
          REQUIRE(fast.second == odometer.second);
          REQUIRE(fast.first == odometer.first); // the same terms in the same order
          ++compared;
          weighed += fast.first > 0.0;
        }
  CHECK(compared == 4 * 3 * 145 * 49);
  CHECK(weighed > compared / 4); // most offsets weigh some covered point
}

TEST_CASE("a grain inside water: no fluid neighbour and not the grain is surface",
          "[free_surface]") {
  constexpr int n = 30;
  const ParticleCloud<2> cloud = block_with_grain(n, l0, 5.0);
  const std::size_t grain = cloud.size() - 1;
  const auto covered = surface_of<AreaCoveredSurface>(cloud);
  CHECK(covered[grain] == 0);
  int flagged = 0;
  for (std::size_t i = 0; i < grain; ++i)
    flagged += depth<2>(cloud.position[i], n, l0) >= 4.0 && covered[i];
  CHECK(flagged == 0);
}

TEST_CASE("fluid facing a dry grain across an air gap: the facing column is surface",
          "[free_surface]") {
  // A 12 x 12 block on [0, 12 l0]^2 and a 5 l0 grain whose surface is 2.5 l0 beyond the block's
  // right face (centre at x = 12 l0 + 2.5 l0 + 2.5 l0), level with the block's middle.
  constexpr int n = 12;
  ParticleCloud<2> cloud = square_block<2>(n, l0);
  cloud.add(ParticleKind::soil, 5.0 * l0, 2650.0, Vec<2>((n + 5.0) * l0, 0.5 * n * l0));
  const auto covered = surface_of<AreaCoveredSurface>(cloud);
  const auto seed = surface_of<AreaSurface>(cloud);
  int facing = 0, covered_flags = 0, seed_flags = 0;
  for (std::size_t i = 0; i + 1 < cloud.size(); ++i) {
    const Vec<2>& x = cloud.position[i];
    if (x.x() > (n - 1) * l0 && std::abs(x.y() - 0.5 * n * l0) < 2.0 * l0) {
      ++facing;
      covered_flags += covered[i];
      seed_flags += seed[i];
    }
  }
  REQUIRE(facing == 4);
  CHECK(covered_flags == facing);
  // Toyota & Kobayashi's form counts the whole grain at the fluid-grain radius 6.3 l0: the column
  // reads interior (the reason for the covered variant).
  CHECK(seed_flags == 0);
}

TEST_CASE("a dry pile of grains: the top grain is surface", "[free_surface]") {
  // Rows 3-2-1 of 5 l0 grains touching, no fluid.
  const double L = 5.0 * l0;
  ParticleCloud<2> cloud;
  const double h = L * std::sqrt(3.0) / 2.0;
  for (int row = 0; row < 3; ++row)
    for (int k = 0; k < 3 - row; ++k)
      cloud.add(ParticleKind::soil, L, 2650.0, Vec<2>((k + 0.5 * row) * L, row * h));
  const auto covered = surface_of<AreaCoveredSurface>(cloud);
  const auto seed = surface_of<AreaSurface>(cloud);
  const std::size_t top = cloud.size() - 1;
  CHECK(covered[top] == 1);
  int covered_surface = 0, seed_surface = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    covered_surface += covered[i];
    seed_surface += seed[i];
  }
  CHECK(covered_surface == static_cast<int>(cloud.size())); // every grain of a dry pile touches air
  WARN("seed area test: " << seed_surface << " of " << cloud.size() << " dry grains surface");
}
