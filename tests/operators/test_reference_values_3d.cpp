// 3-D reference values (operators/reference_values.hpp) against independent brute-force sums over
// the simple cubic lattice of spacing l0: for the centre particle at the origin and every lattice
// point m l0, m = (i, j, k) integer, m != 0 (and |m| >= (L/l0 + 1)/2 for a grain of diameter L),
//   w(r, R)    = R/r - 1 for 0 < r < R, 0 otherwise,
//   n0         = sum s w(r, R_n),            n0_lap = sum s w(r, R_lap),
//   lambda0    = sum r^2 s w(r, R_lap) / n0_lap,
//   N0         = #{ m : w(r, R_n) > 0 },
//   V0         = sum l0^3 w(r, R_n),         V0_scaled = sum l0^3 s w(r, R_n),
// with R = re l0 (uniform radius) or re (L + l0)/2 (averaged radius) and s the weight scaling
// (1, L_j/L_i or (L_j/L_i)^3). The sums are written here from these definitions, not from the code.
#include "operators/policies.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mpslab;

namespace {

struct LatticeSums {
  double n0 = 0, n0_lap = 0, lambda0 = 0, N0 = 0, V0 = 0, V0_scaled = 0;
};

double kernel_weight(double r, double R) {
  return (r > 0.0 && r < R) ? R / r - 1.0 : 0.0;
}

// The sums for a centre particle of diameter L = ratio l0 at the origin of the simple cubic lattice
// of spacing l0, lattice points within (ratio + 1)/2 l0 of it left out (the origin among them).
// R_n, R_lap are the pair radii and s the weight factor of a lattice point (a fluid particle of
// diameter l0) seen from the centre.
LatticeSums brute_force(double l0, double ratio, double R_n, double R_lap, double s) {
  LatticeSums sums;
  double r2w_lap = 0.0;
  const double excluded = 0.5 * (ratio + 1.0) * (1.0 - 1e-9); // in l0
  const int reach = static_cast<int>(std::ceil(std::max(R_n, R_lap) / l0)) + 1;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k) {
        const double m = std::sqrt(double(i * i + j * j + k * k));
        if (m == 0.0 || m < excluded)
          continue;
        const double r = m * l0;
        const double w_n = kernel_weight(r, R_n), w_lap = kernel_weight(r, R_lap);
        sums.n0 += s * w_n;
        sums.n0_lap += s * w_lap;
        r2w_lap += r * r * s * w_lap;
        sums.N0 += w_n > 0.0 ? 1.0 : 0.0;
        sums.V0 += l0 * l0 * l0 * w_n;
        sums.V0_scaled += l0 * l0 * l0 * s * w_n;
      }
  sums.lambda0 = r2w_lap / sums.n0_lap;
  return sums;
}

void check_equal(const ReferenceValue& v, const LatticeSums& expected) {
  CHECK(v.n0 == Approx(expected.n0).epsilon(1e-12));
  CHECK(v.n0_lap == Approx(expected.n0_lap).epsilon(1e-12));
  CHECK(v.lambda0 == Approx(expected.lambda0).epsilon(1e-12));
  CHECK(v.N0 == expected.N0);
  CHECK(v.V0 == Approx(expected.V0).epsilon(1e-12));
  CHECK(v.V0_scaled == Approx(expected.V0_scaled).epsilon(1e-12));
}

} // namespace

TEST_CASE("3D fluid lattice: every reference value equals the brute-force cubic lattice sum",
          "[reference][3d]") {
  const double l0 = 0.005;
  for (const double re : {2.1, 3.1, 4.0}) {
    INFO("re_n = re_lap = " << re << " l0");
    const ReferenceValue v =
        lattice_reference_value<UniformRadius, NoWeightScaling, 3>(NeighbourParams{re, re, l0}, l0);
    check_equal(v, brute_force(l0, 1.0, re * l0, re * l0, 1.0));
  }
  SECTION("the two radii are kept apart: re_n = 2.1, re_lap = 4.0") {
    const ReferenceValue v = lattice_reference_value<UniformRadius, NoWeightScaling, 3>(
        NeighbourParams{2.1, 4.0, l0}, l0);
    check_equal(v, brute_force(l0, 1.0, 2.1 * l0, 4.0 * l0, 1.0));
  }
}

TEST_CASE("3D fluid lattice: hand-checkable counts and sums", "[reference][3d]") {
  const double l0 = 0.005;
  auto lattice = [&](double re) {
    return lattice_reference_value<UniformRadius, NoWeightScaling, 3>(NeighbourParams{re, re, l0},
                                                                      l0);
  };
  // Shells of the simple cubic lattice, |m|^2 : count = 1:6, 2:12, 3:8, 4:6, 5:24, 6:24, 8:12,
  // 9:30 (6 of (3,0,0), 24 of (2,2,1)), 10:24, 11:24, 12:8, 13:24, 14:48, 16:6 (none at 7, 15).
  CHECK(lattice(2.1).N0 == 32.0);  // 6 + 12 + 8 + 6, up to |m| = 2
  CHECK(lattice(3.1).N0 == 122.0); // + 24 + 24 + 12 + 30, up to |m| = 3
  CHECK(lattice(4.0).N0 == 250.0); // + 24 + 24 + 8 + 24 + 48; |m| = 4 gives w = 0
  // n0 and lambda0 at re = 2.1 shell by shell: w = 2.1/|m| - 1 on the shells |m|^2 = 1, 2, 3, 4.
  const double w1 = 1.1, w2 = 2.1 / std::sqrt(2.0) - 1.0, w3 = 2.1 / std::sqrt(3.0) - 1.0,
               w4 = 0.05;
  const double n0 = 6 * w1 + 12 * w2 + 8 * w3 + 6 * w4;
  const double lambda0 = (6 * 1 * w1 + 12 * 2 * w2 + 8 * 3 * w3 + 6 * 4 * w4) / n0; // in l0^2
  const ReferenceValue v = lattice(2.1);
  CHECK(v.n0 == Approx(n0).epsilon(1e-12));
  CHECK(v.n0 == Approx(14.4186).margin(5e-5));
  CHECK(v.lambda0 / (l0 * l0) == Approx(lambda0).epsilon(1e-12));
  CHECK(v.lambda0 / (l0 * l0) == Approx(1.7017).margin(5e-5));
  // One diameter: V0 = l0^3 n0 (a volume per neighbour, not the 2-D area l0^2), V0_scaled = V0.
  CHECK(v.V0 == Approx(l0 * l0 * l0 * v.n0).epsilon(1e-12));
  CHECK(v.V0_scaled == Approx(v.V0).epsilon(1e-12));
}

TEST_CASE("3D lattice constants do not depend on l0 in units of l0", "[reference][3d]") {
  const NeighbourParams coarse{2.1, 3.1, 0.01}, fine{2.1, 3.1, 0.001};
  const ReferenceValue a =
      lattice_reference_value<UniformRadius, NoWeightScaling, 3>(coarse, coarse.l0);
  const ReferenceValue b =
      lattice_reference_value<UniformRadius, NoWeightScaling, 3>(fine, fine.l0);
  CHECK(a.n0 == Approx(b.n0).epsilon(1e-12));
  CHECK(a.N0 == b.N0);
  CHECK(a.lambda0 / (coarse.l0 * coarse.l0) == Approx(b.lambda0 / (fine.l0 * fine.l0)));
  CHECK(a.V0 / std::pow(coarse.l0, 3) == Approx(b.V0 / std::pow(fine.l0, 3)));
}

TEST_CASE("3D 5x grain: reference values equal the brute-force sums of its cut lattice",
          "[reference][3d]") {
  // A grain of 5 l0 in the cubic lattice sees fluid from 3 l0 on (points at exactly 3 l0 touch and
  // are kept); the averaged radius gives R = re (5 + 1)/2 l0 = 3 re l0.
  const double l0 = 0.005, ratio = 5.0;
  const NeighbourParams params{2.1, 3.1, l0};
  const double R_n = 3.0 * 2.1 * l0, R_lap = 3.0 * 3.1 * l0;
  SECTION("averaged radius, no weight") {
    check_equal(lattice_reference_value<AveragedRadius, NoWeightScaling, 3>(params, ratio * l0),
                brute_force(l0, ratio, R_n, R_lap, 1.0));
  }
  SECTION("averaged radius, length ratio: s = 1/5") {
    check_equal(lattice_reference_value<AveragedRadius, LengthRatioWeight, 3>(params, ratio * l0),
                brute_force(l0, ratio, R_n, R_lap, 1.0 / 5.0));
  }
  SECTION("averaged radius, volume ratio: s = (1/5)^3") {
    check_equal(lattice_reference_value<AveragedRadius, VolumeRatioWeight, 3>(params, ratio * l0),
                brute_force(l0, ratio, R_n, R_lap, 1.0 / 125.0));
  }
  SECTION("uniform radius: 2.1 l0 < 3 l0, no neighbour at re_n") {
    const ReferenceValue v =
        lattice_reference_value<UniformRadius, NoWeightScaling, 3>(params, ratio * l0);
    check_equal(v, brute_force(l0, ratio, 2.1 * l0, 3.1 * l0, 1.0));
    CHECK(v.n0 == 0.0);
    CHECK(v.N0 == 0.0);
  }
  SECTION("hand count: the cut shell |m| = 3 holds 30 points") {
    // R_n = 6.3 l0 reaches every m with 3 <= |m| < 6.3; at re_n = 3.02 / 3 (R_n = 3.02 l0) only the
    // shell |m|^2 = 9 remains.
    const NeighbourParams shell{3.02 / 3.0, 3.1, l0};
    const ReferenceValue v =
        lattice_reference_value<AveragedRadius, NoWeightScaling, 3>(shell, ratio * l0);
    CHECK(v.N0 == 30.0);
    CHECK(v.n0 == Approx(30.0 * (3.02 / 3.0 - 1.0)).epsilon(1e-9));
  }
}

TEST_CASE("3D per-particle reference values: fluid and grains read their lattice values",
          "[reference][3d]") {
  const double l0 = 0.005;
  const NeighbourParams params{2.1, 3.1, l0};
  ParticleCloud<3> cloud;
  cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<3>(0.0, 0.0, 0.0));
  cloud.add(ParticleKind::soil, 5 * l0, 2650.0, Vec<3>(1.0, 0.5, 0.25));
  const ReferenceValues ref = reference_values<AveragedRadius, LengthRatioWeight, 3>(cloud, params);
  REQUIRE(ref.size() == 2);
  const LatticeSums fluid = brute_force(l0, 1.0, 2.1 * l0, 3.1 * l0, 1.0);
  const LatticeSums grain = brute_force(l0, 5.0, 6.3 * l0, 9.3 * l0, 0.2);
  CHECK(ref.n0[0] == Approx(fluid.n0).epsilon(1e-12));
  CHECK(ref.lambda0[0] == Approx(fluid.lambda0).epsilon(1e-12));
  CHECK(ref.N0[0] == fluid.N0);
  CHECK(ref.n0[1] == Approx(grain.n0).epsilon(1e-12));
  CHECK(ref.lambda0[1] == Approx(grain.lambda0).epsilon(1e-12));
  CHECK(ref.V0[1] == Approx(grain.V0).epsilon(1e-12));
  CHECK(ref.N0[1] == grain.N0);
}

TEST_CASE("3D rigid group of 2 x 2 x 2 members: the lattice through its centroid, members in place",
          "[reference][3d]") {
  // Members of diameter l0 at c + (+-1/2, +-1/2, +-1/2) l0; the lattice points c + m l0, each left
  // out when closer than l0 to a member. Seen from the member at c - (1/2, 1/2, 1/2) l0, the other
  // members lie at offsets (a, b, e) in {0, 1}^3 l0 and the lattice points at (m + 1/2) l0.
  const double l0 = 0.005;
  const NeighbourParams params{2.1, 3.1, l0};
  const Vec<3> c(0.2, 0.1, 0.3);
  ParticleCloud<3> group;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int e = 0; e < 2; ++e)
        group.add(ParticleKind::soil, l0, 2650.0, c + Vec<3>(a - 0.5, b - 0.5, e - 0.5) * l0,
                  Vec<3>::Zero(), 4);
  const ReferenceValues ref = reference_values<UniformRadius, NoWeightScaling, 3>(group, params);
  double n0 = 0, n0_lap = 0, r2w = 0, N0 = 0, V0 = 0;
  auto add = [&](double x, double y, double z) { // offset from the member, in l0
    const double r = std::sqrt(x * x + y * y + z * z) * l0;
    const double w_n = kernel_weight(r, 2.1 * l0), w_lap = kernel_weight(r, 3.1 * l0);
    n0 += w_n;
    n0_lap += w_lap;
    r2w += r * r * w_lap;
    N0 += w_n > 0.0 ? 1.0 : 0.0;
    V0 += l0 * l0 * l0 * w_n; // every neighbour, member or lattice point, of diameter l0
  };
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int e = 0; e < 2; ++e)
        if (a + b + e > 0)
          add(a, b, e);
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int k = -6; k <= 6; ++k) {
        const double x = i + 0.5, y = j + 0.5, z = k + 0.5;
        const double dx = std::min(std::abs(x), std::abs(x - 1)),
                     dy = std::min(std::abs(y), std::abs(y - 1)),
                     dz = std::min(std::abs(z), std::abs(z - 1));
        // Within l0 of a member (the nearest one is at offset 0 or 1 along each axis): left out.
        if (dx * dx + dy * dy + dz * dz >= 1.0 - 1e-9)
          add(x, y, z);
      }
  for (std::size_t m = 0; m < group.size(); ++m) { // the cube's symmetry: every member alike
    INFO("member " << m);
    CHECK(ref.n0[m] == Approx(n0).epsilon(1e-12));
    CHECK(ref.n0_lap[m] == Approx(n0_lap).epsilon(1e-12));
    CHECK(ref.lambda0[m] == Approx(r2w / n0_lap).epsilon(1e-12));
    CHECK(ref.N0[m] == N0);
    CHECK(ref.V0[m] == Approx(V0).epsilon(1e-12));
    CHECK(ref.V0_scaled[m] == Approx(V0).epsilon(1e-12));
  }
}
