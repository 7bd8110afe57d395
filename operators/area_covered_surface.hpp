// Covered-area free-surface test (a variant of Toyota & Kobayashi's area test, area_surface.hpp,
// made here for particles of different sizes):
//   A_i = sum_{j!=i} A_ij < c' V0_i,   c' = 0.97,
//   A_ij = V_j w(r_ij, R_ij)                                        if L_j <= 1.5 l0,
//   A_ij = (V_j / K_j) sum_{s=1..K_j} w(|r_ij + a_s l0|, R_i(l0))   otherwise,
// where a_s are the K_j points of the l0 lattice through j's centre that j covers,
// |a_s| < (L_j + l0) / (2 l0) (the lattice points its reference arrangement removes: 25 for
// L_j = 5 l0), and R_i(l0) the radius at which i sees a lattice point
// (ReferenceValues::lattice_point_radius). A large neighbour then counts as the fluid that would
// fill its disc, measured from i like the reference V0_i. In Toyota & Kobayashi's form one grain of
// 5 l0 adds 25 l0^2 w(r, R_ij) with R_ij = 6.3 l0 (fluid-grain) or 10.5 l0 (grain-grain): a front
// particle facing a grain across an air gap, and every grain of a dry pile, read as interior (the
// seed case measured: all 30 dry grains interior, PPE pressures of -36 to +25 kPa in a dry pile).
#pragma once

#include "operators/area_surface.hpp"
#include "operators/kernel.hpp"
#include "operators/policy_parameter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string_view>
#include <utility>

namespace mpslab {

// sum over the lattice points covered by a particle of diameter L at offset r from i of
// w(|r + a l0|, R), and their number. Only points within R of i are weighed (w is zero beyond), and
// none when every covered point is beyond R (|r| >= reach l0 + R): the same sum, without the root
// and division of the zero terms (a 5 l0 grain covers 25 points; a fluid neighbour sees 1-6).
// Any D, the points in odometer order (a_0 fastest); covered_lattice_weight below is the same sum.
template <int D>
std::pair<double, int> covered_lattice_weight_odometer(const Vec<D>& r, double L, double l0,
                                                       double R) {
  const double reach = 0.5 * (L + l0) / l0 * (1.0 - 1e-9);
  const int k = static_cast<int>(std::floor(reach));
  const bool within = r.norm() < reach * l0 + R;
  double sum = 0.0;
  int count = 0;
  std::array<int, D> a;
  a.fill(-k);
  while (true) {
    double a2 = 0.0;
    for (int d = 0; d < D; ++d)
      a2 += static_cast<double>(a[d]) * a[d];
    if (a2 < reach * reach) {
      ++count;
      if (within) {
        Vec<D> x = r;
        for (int d = 0; d < D; ++d)
          x[d] += a[d] * l0;
        const double x2 = x.squaredNorm();
        if (x2 < R * R)
          sum += weight(std::sqrt(x2), R);
      }
    }
    int d = 0;
    for (; d < D; ++d) {
      if (++a[d] <= k)
        break;
      a[d] = -k;
    }
    if (d == D)
      break;
  }
  return {sum, count};
}

// The same sum and count, bit for bit (the same terms in the same order), in 2-D row by row. Row
// a_1 covers a_0 = -h .. h (h the largest with a_0^2 + a_1^2 < reach^2, found from k down); a row
// whose |r_1 + a_1 l0| >= R adds nothing, and in the others only the a_0 with |r_0 + a_0 l0|
// possibly below R are weighed (the range widened by a point on each side, so that rounding never
// drops a term; each is still tested as above). A fluid particle 4 l0 from a 5 l0 grain weighs one
// column of 5 points instead of testing 25 (callgrind, docs/performance.md).
template <int D>
std::pair<double, int> covered_lattice_weight(const Vec<D>& r, double L, double l0, double R) {
  if constexpr (D != 2) {
    return covered_lattice_weight_odometer<D>(r, L, l0, R);
  } else {
    const double reach = 0.5 * (L + l0) / l0 * (1.0 - 1e-9);
    const int k = static_cast<int>(std::floor(reach));
    const bool within = r.norm() < reach * l0 + R;
    const double R2 = R * R;
    double sum = 0.0;
    int count = 0;
    for (int a1 = -k; a1 <= k; ++a1) {
      int h = k;
      while (h >= 0 && static_cast<double>(h) * h + static_cast<double>(a1) * a1 >= reach * reach)
        --h;
      if (h < 0)
        continue;
      count += 2 * h + 1;
      const double y = r[1] + a1 * l0;
      if (!within || y * y >= R2)
        continue;
      // |r_0 + a_0 l0| < R  <=>  (-R - r_0) / l0 < a_0 < (R - r_0) / l0
      const int lo = std::max(-h, static_cast<int>(std::floor((-R - r[0]) / l0)));
      const int hi = std::min(h, static_cast<int>(std::ceil((R - r[0]) / l0)));
      for (int a0 = lo; a0 <= hi; ++a0) {
        Vec<2> x = r;
        x[0] += a0 * l0;
        x[1] += a1 * l0;
        const double x2 = x.squaredNorm();
        if (x2 < R2)
          sum += weight(std::sqrt(x2), R);
      }
    }
    return {sum, count};
  }
}

struct AreaCoveredSurface {
  static constexpr std::string_view name = "area_covered";
  static constexpr std::string_view description =
      "area test with large neighbours counted by the lattice points they cover, c' = 0.97";
  double c = 0.97;
  static constexpr auto parameters() {
    return std::array{PolicyParameter<AreaCoveredSurface>{
        "area_c", &AreaCoveredSurface::c, 0.0, 1.0, true,
        "surface when the neighbours cover less than c' of the full area"}};
  }

  template <int D>
  bool at(std::size_t i, NeighbourRange<D> pairs, const ParticleCloud<D>& cloud,
          const ReferenceValues& ref, std::span<const double> /*n*/) const {
    const double l0 = ref.l0;
    const double R = ref.lattice_point_radius(cloud.diameter[i]);
    const double threshold = c * ref.V0[i];
    // Every term is >= 0, so the sum can stop once it reaches the threshold: the particle is
    // interior, whatever the pairs left (the large neighbours' lattice sums are the costly ones).
    double area = 0.0;
    for (const auto& pair : pairs) {
      const double L_j = cloud.diameter[pair.j];
      if (L_j <= 1.5 * l0) {
        area += particle_volume<D>(L_j) * pair.w_n_raw;
      } else {
        if (area >= threshold)
          return false;
        const auto [sum, count] = covered_lattice_weight<D>(pair.r, L_j, l0, R);
        area += particle_volume<D>(L_j) / count * sum;
      }
    }
    return area < threshold;
  }
};

} // namespace mpslab
