// The per-step neighbour list every operator reads (design.md "Policies").
//
// Radius and weight-scaling policies are applied once, here: each stored pair (i, j) holds
//   r      = r_j - r_i,   dist = |r|,
//   w_n    = s(L_i, L_j) w(dist, R_n(i, j))    weight at the number-density radius re_n,
//   size-scaled, w_lap  = s(L_i, L_j) w(dist, R_lap(i, j))  weight at the Laplacian radius re_lap,
//   size-scaled, w_n_raw = w(dist, R_n(i, j))               unscaled, for the area free-surface
//   test,
// so the pair loops of the operators are static and read nothing else. Pairs at zero distance are
// left out (the weight is singular there; coincident particles are a fault reported by the step).
#pragma once

#include "operators/kernel.hpp"
#include "operators/neighbour_search.hpp"
#include "operators/particle_cloud.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mpslab {

struct NeighbourParams {
  double re_n = 2.1;   // number density, gradient, divergence radius, in diameters
  double re_lap = 3.1; // Laplacian radius, in diameters
  double l0 = 0.005;   // fluid particle diameter (the uniform radius is re * l0)
  double skin =
      0.0; // extra search distance (m): pairs stay valid while particles move less than skin / 2
};

template <int D>
struct NeighbourPair {
  int j;
  Vec<D> r;
  double dist;
  double w_n;
  double w_lap;
  double w_n_raw;
};

template <int D>
struct NeighbourList {
  std::vector<std::size_t> offset; // size N + 1
  std::vector<NeighbourPair<D>> pairs;

  std::size_t size() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::span<const NeighbourPair<D>> of(std::size_t i) const {
    return {pairs.data() + offset[i], offset[i + 1] - offset[i]};
  }
};

// Builds the neighbour list with radius policy R and weight-scaling policy S; every pair within the
// larger of the two radii is kept (w_n is zero beyond R_n).
template <class R, class S, int D>
void build_neighbour_list(const ParticleCloud<D>& cloud, const NeighbourParams& params,
                          NeighbourList<D>& list) {
  const double re_max = std::max(params.re_n, params.re_lap);
  const double l0 = params.l0;
  auto pair_radius = [&](double L_i, double L_j) {
    return R::radius(re_max, L_i, L_j, l0) + params.skin;
  };
  const CellGridSearch<D, decltype(pair_radius)> search(cloud.position, cloud.diameter,
                                                        pair_radius);

  search.for_each_particle_pairs(
      list.offset, list.pairs, [&](std::size_t i, std::size_t j, const Vec<D>& r, double dist) {
        const double L_i = cloud.diameter[i], L_j = cloud.diameter[j];
        const double s = S::template scale<D>(L_i, L_j);
        const double w_raw = weight(dist, R::radius(params.re_n, L_i, L_j, l0));
        return NeighbourPair<D>{static_cast<int>(j),
                                r,
                                dist,
                                s * w_raw,
                                s * weight(dist, R::radius(params.re_lap, L_i, L_j, l0)),
                                w_raw};
      });
}

// Recomputes r, dist and the weights of the stored pairs at the cloud's current positions (a list
// built with a skin stays complete while no particle has moved more than skin / 2 since the build).
template <class R, class S, int D>
void refresh_neighbour_list(const ParticleCloud<D>& cloud, const NeighbourParams& params,
                            NeighbourList<D>& list) {
  const auto n = static_cast<std::int64_t>(list.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const double L_i = cloud.diameter[i];
    for (std::size_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      NeighbourPair<D>& pair = list.pairs[k];
      const double L_j = cloud.diameter[pair.j];
      pair.r = cloud.position[pair.j] - cloud.position[i];
      pair.dist = pair.r.norm();
      const double s = S::template scale<D>(L_i, L_j);
      pair.w_n_raw = weight(pair.dist, R::radius(params.re_n, L_i, L_j, params.l0));
      pair.w_n = s * pair.w_n_raw;
      pair.w_lap = s * weight(pair.dist, R::radius(params.re_lap, L_i, L_j, params.l0));
    }
  }
}

} // namespace mpslab
