// The lattice order of the PPE unknowns (methods/ppe_system.hpp order_in_lattice): rows of bins of
// the smallest diameter bottom-up, left to right within a row, whatever order the particles come
// in; a far particle coarsens the bins instead of allocating O(extent / h) of them, and a
// non-finite position leaves every particle in the order once.
#include "methods/ppe_system.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

using namespace mpslab;

namespace {

constexpr double h = 0.01;

// A jittered nx x ny lattice of spacing h, added to the cloud in a shuffled order; site s = (s %
// nx, s / nx) is particle at[s].
ParticleCloud<2> shuffled_lattice(int nx, int ny, std::vector<int>& at) {
  std::vector<int> site(static_cast<std::size_t>(nx * ny));
  std::iota(site.begin(), site.end(), 0);
  std::shuffle(site.begin(), site.end(), std::mt19937(17));
  std::mt19937 jitter_seed(23);
  std::uniform_real_distribution<double> jitter(-0.2 * h, 0.2 * h);
  ParticleCloud<2> cloud;
  at.assign(site.size(), -1);
  for (int s : site) {
    const Vec<2> x((s % nx + 0.5) * h + jitter(jitter_seed),
                   (s / nx + 0.5) * h + jitter(jitter_seed));
    at[static_cast<std::size_t>(s)] =
        static_cast<int>(cloud.add(ParticleKind::fluid, h, 1000.0, x));
  }
  return cloud;
}

} // namespace

TEST_CASE("order_in_lattice: rows bottom-up and left to right whatever the particle order",
          "[methods]") {
  const int nx = 9, ny = 7;
  std::vector<int> at;
  ParticleCloud<2> cloud = shuffled_lattice(nx, ny, at);
  // A grain of 3 h in the middle of the domain does not widen the bins (the smallest diameter
  // sets them); its centre is in bin row 2, bin column 4 of the fluid lattice.
  cloud.add(ParticleKind::soil, 3 * h, 2650.0, Vec<2>(4.45 * h, 2.55 * h));
  std::vector<int> rows(cloud.size());
  std::iota(rows.begin(), rows.end(), 0);
  rows = order_in_lattice(cloud, rows); // positions in 0 .. n - 1 are the particles
  // The bins start half a spacing below the lowest centre (0.3 .. 0.7 h), so each site is at
  // least 0.1 h inside its own bin: the order is the sites' row-major order, with the grain after
  // the site of its bin (the given order within a bin).
  std::vector<int> expected;
  for (int s = 0; s < nx * ny; ++s) {
    expected.push_back(at[static_cast<std::size_t>(s)]);
    if (s == 2 * nx + 4)
      expected.push_back(nx * ny);
  }
  CHECK(rows == expected);
}

TEST_CASE("order_in_lattice: a far particle coarsens the bins and the rows stay bottom-up",
          "[methods]") {
  const int nx = 6, ny = 5;
  std::vector<int> at;
  ParticleCloud<2> cloud = shuffled_lattice(nx, ny, at);
  cloud.add(ParticleKind::fluid, h, 1000.0, Vec<2>(1e7 * h, 0.5 * h)); // 10^7 bins wide
  std::vector<int> rows(cloud.size());
  std::iota(rows.begin(), rows.end(), 0);
  rows = order_in_lattice(cloud, rows); // positions in 0 .. n - 1 are the particles
  // x has coarse bins now (all the lattice in the first), y its bins of h: the bottom row's six
  // sites in any order, then the far particle, then each row above.
  auto row_of_site = [&](int particle) {
    for (int s = 0; s < nx * ny; ++s)
      if (at[static_cast<std::size_t>(s)] == particle)
        return s / nx;
    return -1;
  };
  REQUIRE(rows.size() == cloud.size());
  CHECK(rows[nx] == nx * ny);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k == static_cast<std::size_t>(nx))
      continue;
    const std::size_t site_k = k < static_cast<std::size_t>(nx) ? k : k - 1;
    CHECK(row_of_site(rows[k]) == static_cast<int>(site_k) / nx);
  }
}

TEST_CASE("order_in_lattice: a cloud with a non-finite position keeps every particle once",
          "[methods]") {
  std::vector<int> at;
  ParticleCloud<2> cloud = shuffled_lattice(4, 3, at);
  const double bad =
      GENERATE(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity());
  cloud.position[5].x() = bad;
  std::vector<int> rows(cloud.size());
  std::iota(rows.begin(), rows.end(), 0);
  rows = order_in_lattice(cloud, rows); // positions in 0 .. n - 1 are the particles
  std::vector<int> sorted = rows;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k)
    CHECK(sorted[k] == static_cast<int>(k));
}
