// Neighbour-list build (cell grids per size class, radius and weights stored per pair) for 10^4,
// 10^5 and 10^6 particles: a uniform cloud (square lattice, jittered) and a ratio-5 cloud (2 % of
// the particles 5 l0 across, placed among the small ones). Reported as ns per particle (counter
// "ns_per_particle") and pairs per particle.
//   build/benchmarks/bench_neighbours --benchmark_filter=. --benchmark_repetitions=5
#include "operators/averaged_radius.hpp"
#include "operators/length_ratio_weight.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/uniform_radius.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace mpslab;

namespace {

ParticleCloud<2> cloud_of(std::size_t n, double large_fraction) {
  const double l0 = 0.005;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.1 * l0, 0.1 * l0), u(0.0, 1.0);
  ParticleCloud<2> cloud;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec<2> x((k % side + 0.5) * l0 + jitter(rng), (k / side + 0.5) * l0 + jitter(rng));
    cloud.add(ParticleKind::fluid, u(rng) < large_fraction ? 5 * l0 : l0, 1000.0, x);
  }
  return cloud;
}

template <class Radius>
void build(benchmark::State& state, double large_fraction) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const ParticleCloud<2> cloud = cloud_of(n, large_fraction);
  const NeighbourParams params{2.1, 3.1, 0.005};
  NeighbourList<2> list;
  for (auto _ : state) {
    build_neighbour_list<Radius, LengthRatioWeight>(cloud, params, list);
    benchmark::DoNotOptimize(list.pairs.data());
  }
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pairs_per_particle"] =
      static_cast<double>(list.pairs.size()) / static_cast<double>(n);
}

void uniform_cloud(benchmark::State& state) {
  build<UniformRadius>(state, 0.0);
}
void ratio5_cloud(benchmark::State& state) {
  build<AveragedRadius>(state, 0.02);
}

} // namespace

BENCHMARK(uniform_cloud)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(ratio5_cloud)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
