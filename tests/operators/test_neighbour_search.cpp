// Neighbour search against brute force: one size, two sizes (ratio 5 and 10), 2D and 3D, particles
// on cell borders, uniform and averaged radii. The neighbour sets must be identical; a refreshed
// list must give the same sums as a fresh search.
#include "operators/averaged_radius.hpp"
#include "operators/length_ratio_weight.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/no_weight_scaling.hpp"
#include "operators/uniform_radius.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <utility>

using namespace mpslab;

namespace {

template <int D>
ParticleCloud<D> random_cloud(std::size_t n, double small, double ratio, double large_fraction,
                              unsigned seed, bool on_cell_borders) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleCloud<D> cloud;
  const double box = small * std::pow(static_cast<double>(n), 1.0 / D);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> x = Vec<D>::Zero();
    for (int k = 0; k < D; ++k) {
      x[k] = u(rng) * box;
      // Snap some coordinates onto cell borders of the uniform grid (cells of half the search
      // radius 3.1 small), and some onto multiples of re_n.
      if (on_cell_borders && i % 3 == 0)
        x[k] = std::round(x[k] / (2.1 * small)) * 2.1 * small;
      if (on_cell_borders && i % 3 == 1)
        x[k] = std::round(x[k] / (1.55 * small)) * 1.55 * small;
    }
    const double L = u(rng) < large_fraction ? small * ratio : small;
    cloud.add(ParticleKind::fluid, L, 1000.0, x);
  }
  return cloud;
}

template <class R, int D>
std::set<std::pair<int, int>> brute_force(const ParticleCloud<D>& cloud, const NeighbourParams& p) {
  std::set<std::pair<int, int>> out;
  const double re = std::max(p.re_n, p.re_lap);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    for (std::size_t j = 0; j < cloud.size(); ++j) {
      if (i == j)
        continue;
      const double d = (cloud.position[j] - cloud.position[i]).norm();
      if (d > 0.0 && d < R::radius(re, cloud.diameter[i], cloud.diameter[j], p.l0))
        out.emplace(static_cast<int>(i), j);
    }
  return out;
}

template <class R, int D>
void check_against_brute_force(const ParticleCloud<D>& cloud, const NeighbourParams& p) {
  NeighbourList<D> list;
  build_neighbour_list<R, NoWeightScaling>(cloud, p, list);
  std::set<std::pair<int, int>> found;
  std::size_t total = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    for (const auto& pair : list.of(i)) {
      found.emplace(static_cast<int>(i), pair.j);
      ++total;
    }
  const auto expected = brute_force<R>(cloud, p);
  REQUIRE(total == found.size()); // no pair listed twice
  REQUIRE(found == expected);
}

} // namespace

TEMPLATE_TEST_CASE("neighbour search equals brute force", "[neighbours]", UniformRadius,
                   AveragedRadius) {
  const NeighbourParams p{2.1, 3.1, 0.01};
  SECTION("2D one size") {
    check_against_brute_force<TestType>(random_cloud<2>(800, 0.01, 1.0, 0.0, 1, false), p);
  }
  SECTION("2D one size, on cell borders") {
    check_against_brute_force<TestType>(random_cloud<2>(800, 0.01, 1.0, 0.0, 2, true), p);
  }
  SECTION("2D ratio 5") {
    check_against_brute_force<TestType>(random_cloud<2>(800, 0.01, 5.0, 0.05, 3, true), p);
  }
  SECTION("2D ratio 10") {
    check_against_brute_force<TestType>(random_cloud<2>(800, 0.01, 10.0, 0.02, 4, true), p);
  }
  SECTION("3D one size") {
    check_against_brute_force<TestType>(random_cloud<3>(600, 0.01, 1.0, 0.0, 5, true), p);
  }
  SECTION("3D ratio 5") {
    check_against_brute_force<TestType>(random_cloud<3>(600, 0.01, 5.0, 0.05, 6, false), p);
  }
  SECTION("3D ratio 10") {
    check_against_brute_force<TestType>(random_cloud<3>(600, 0.01, 10.0, 0.02, 7, true), p);
  }
}

TEST_CASE("pairs at exactly the radius are left out (squared-distance test)", "[neighbours]") {
  // Integer lattice, l0 = 1, R = 3: distances 3 and sqrt(9) are exact, and must be excluded as
  // dist < R excludes them; sqrt(8) < 3 stays.
  ParticleCloud<2> cloud;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 30; ++x)
      cloud.add(ParticleKind::fluid, 1.0, 1000.0, Vec<2>(x, y));
  check_against_brute_force<UniformRadius>(cloud, NeighbourParams{2.1, 3.0, 1.0});
}

TEST_CASE("pairs come in increasing j whether neighbours are numbered close or far apart",
          "[neighbours]") {
  // 150 x 150 lattice: numbered row by row, a particle's neighbours span a few hundred indices;
  // shuffled, they span up to the whole cloud (past the bitmap sort's 2^14 range).
  const int side = 150;
  std::vector<int> label(side * side);
  std::iota(label.begin(), label.end(), 0);
  std::shuffle(label.begin(), label.end(), std::mt19937(5));
  ParticleCloud<2> in_rows, shuffled;
  std::vector<Vec<2>> at(label.size());
  for (int k = 0; k < side * side; ++k)
    at[label[k]] = Vec<2>(0.01 * (k % side), 0.01 * (k / side));
  for (int k = 0; k < side * side; ++k) {
    in_rows.add(ParticleKind::fluid, 0.01, 1000.0, Vec<2>(0.01 * (k % side), 0.01 * (k / side)));
    shuffled.add(ParticleKind::fluid, 0.01, 1000.0, at[k]);
  }
  const NeighbourParams p{2.1, 3.1, 0.01};
  NeighbourList<2> a, b;
  build_neighbour_list<UniformRadius, NoWeightScaling>(in_rows, p, a);
  build_neighbour_list<UniformRadius, NoWeightScaling>(shuffled, p, b);
  REQUIRE(a.pairs.size() == b.pairs.size());
  bool increasing = true, same = true;
  for (int k = 0; k < side * side; ++k) {
    std::set<int> from_a, from_b;
    for (const NeighbourList<2>* list : {&a, &b}) {
      const int i = list == &a ? k : label[k];
      int last = -1;
      for (const auto& pair : list->of(i)) {
        increasing = increasing && pair.j > last;
        last = pair.j;
        if (list == &a)
          from_a.insert(label[pair.j]);
        else
          from_b.insert(pair.j);
      }
    }
    same = same && from_a == from_b;
  }
  CHECK(increasing);
  CHECK(same);
}

TEST_CASE("stored weights follow the radius and weight policies", "[neighbours]") {
  ParticleCloud<2> cloud;
  cloud.add(ParticleKind::fluid, 0.005, 1000.0, Vec<2>(0.0, 0.0));
  cloud.add(ParticleKind::soil, 0.025, 2650.0, Vec<2>(0.02, 0.0));
  const NeighbourParams p{2.1, 3.1, 0.005};
  NeighbourList<2> list;
  build_neighbour_list<AveragedRadius, LengthRatioWeight>(cloud, p, list);
  REQUIRE(list.of(0).size() == 1);
  const auto& pair = list.of(0)[0];
  const double R_n = 2.1 / 2 * (0.005 + 0.025);
  CHECK(pair.w_n_raw == Approx(R_n / 0.02 - 1.0));
  CHECK(pair.w_n == Approx(5.0 * (R_n / 0.02 - 1.0)));
  CHECK(list.of(1)[0].w_n == Approx(0.2 * (R_n / 0.02 - 1.0)));
  CHECK(pair.r.x() == Approx(0.02));
}

TEST_CASE("a refreshed list sums to the same bits as a fresh search (pairs in increasing j)",
          "[neighbours]") {
  // The MPS step keeps its list across steps while no particle moved more than half the skin;
  // pairs beyond the radius then carry zero weights, which add nothing, in the same j order.
  auto cloud = random_cloud<2>(500, 0.01, 5.0, 0.1, 3, false);
  NeighbourParams p{2.1, 3.1, 0.01};
  p.skin = 0.4 * p.l0;
  NeighbourList<2> kept, fresh;
  build_neighbour_list<AveragedRadius, LengthRatioWeight>(cloud, p, kept);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  for (auto& x : cloud.position) {
    const double a = angle(rng);
    x += 0.45 * p.skin * Vec<2>(std::cos(a), std::sin(a));
  }
  refresh_neighbour_list<AveragedRadius, LengthRatioWeight>(cloud, p, kept);
  build_neighbour_list<AveragedRadius, LengthRatioWeight>(cloud, p, fresh);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    double sums[2][4] = {};
    int last_j = -1;
    for (const auto& pair : fresh.of(i)) {
      CHECK(pair.j > last_j);
      last_j = pair.j;
    }
    for (int which = 0; which < 2; ++which)
      for (const auto& pair : (which == 0 ? kept : fresh).of(i)) {
        sums[which][0] += pair.w_n;
        sums[which][1] += pair.w_lap;
        sums[which][2] += pair.w_n_raw;
        sums[which][3] += pair.w_lap * pair.r.x() / pair.r2;
      }
    for (int k = 0; k < 4; ++k)
      CHECK(sums[0][k] == sums[1][k]);
  }
}
