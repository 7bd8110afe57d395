// Particle arrangements shared by the operator tests: square / cubic blocks of spacing l0, jittered
// blocks (seeded GSL generator), a block with one large grain in the middle, and the particles deep
// enough inside to have a full neighbourhood at a given reach.
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/reference_values.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace mpslab::testing {

// n^D particles of diameter l0, centres at (k + 1/2) l0.
template <int D>
ParticleCloud<D> square_block(int n, double l0, ParticleKind kind = ParticleKind::fluid) {
  ParticleCloud<D> cloud;
  std::array<int, D> m{};
  while (true) {
    Vec<D> x;
    for (int k = 0; k < D; ++k)
      x[k] = (m[k] + 0.5) * l0;
    cloud.add(kind, l0, 1000.0, x);
    int k = 0;
    for (; k < D; ++k) {
      if (++m[k] < n)
        break;
      m[k] = 0;
    }
    if (k == D)
      break;
  }
  return cloud;
}

// Every coordinate moved by a uniform random offset in [-amplitude, amplitude] l0 (GSL mt19937,
// fixed seed).
template <int D>
void jitter(ParticleCloud<D>& cloud, double amplitude, double l0, unsigned long seed) {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  for (auto& x : cloud.position)
    for (int k = 0; k < D; ++k)
      x[k] += gsl_ran_flat(rng, -amplitude, amplitude) * l0;
  gsl_rng_free(rng);
}

// A 2D block of n x n fluid particles with one soil grain of diameter ratio * l0 at the lattice
// point nearest the centre; fluid closer than (L + l0)/2 to the grain is left out (the grain's
// reference arrangement).
inline ParticleCloud<2> block_with_grain(int n, double l0, double ratio) {
  const ParticleCloud<2> block = square_block<2>(n, l0);
  const Vec<2> centre = block.position[(n / 2) * n + n / 2];
  const double L = ratio * l0;
  ParticleCloud<2> cloud;
  for (const auto& x : block.position)
    if ((x - centre).norm() >= 0.5 * (L + l0) * (1.0 - 1e-9))
      cloud.add(ParticleKind::fluid, l0, 1000.0, x);
  cloud.add(ParticleKind::soil, L, 2650.0, centre);
  return cloud;
}

// Distance from a particle centre to the block's outer face, in l0 (the block spans [0, n l0]^D).
template <int D>
double depth(const Vec<D>& x, int n, double l0) {
  double d = 1e300;
  for (int k = 0; k < D; ++k)
    d = std::min({d, x[k] / l0, n - x[k] / l0});
  return d;
}

// Particles whose whole neighbourhood of radius reach (in l0) lies inside the block.
template <int D>
std::vector<std::size_t> interior(const ParticleCloud<D>& cloud, int n, double l0, double reach) {
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (depth<D>(cloud.position[i], n, l0) > reach + 0.5)
      inside.push_back(i);
  return inside;
}

template <class R, class S, int D>
struct Prepared {
  NeighbourList<D> list;
  ReferenceValues ref;
  Prepared(const ParticleCloud<D>& cloud, const NeighbourParams& params) {
    build_neighbour_list<R, S>(cloud, params, list);
    ref = reference_values<R, S, D>(cloud, params);
  }
};

} // namespace mpslab::testing
