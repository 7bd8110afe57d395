// The particle arrangements of one resolution n (n particles a side of the box, l0 = B / n):
//   lattice     centres at (k + 1/2) l0 along every axis (square in 2-D, simple cubic in 3-D);
//   jitter_a    the lattice with each coordinate moved by a uniform offset in [-a, a] l0 (GSL
//               mt19937, seed + n, the same draws for every a);
//   two_size    the lattice with a centred block of m^d grains of diameter ratio l0 (ratio a whole
//               number), each grain on the place of ratio^d small particles (the same volume),
//               m = max(1, round(n / 20)): the block stays about B/4 wide.
// Particles are listed with the first coordinate slowest.
#include "operator_accuracy.hpp"

#include <gsl/gsl_randist.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace mpslab::operator_accuracy {
namespace {

// Calls f(index) for every index in {0 .. n-1}^D, the first coordinate slowest.
template <int D, class F>
void for_each_index(int n, F&& f) {
  std::array<int, D> index{};
  while (true) {
    f(index);
    int k = D - 1;
    for (; k >= 0; --k) {
      if (++index[k] < n)
        break;
      index[k] = 0;
    }
    if (k < 0)
      return;
  }
}

template <int D>
Vec<D> cell_centre(const std::array<int, D>& index, double l0) {
  Vec<D> x;
  for (int k = 0; k < D; ++k)
    x[k] = (index[k] + 0.5) * l0;
  return x;
}

template <int D>
ParticleCloud<D> lattice(int n, double l0) {
  ParticleCloud<D> cloud;
  for_each_index<D>(n, [&](const std::array<int, D>& index) {
    cloud.add(ParticleKind::fluid, l0, 1000.0, cell_centre<D>(index, l0));
  });
  return cloud;
}

template <int D>
ParticleCloud<D> two_size(int n, double l0, int ratio) {
  const int m = std::max(1, static_cast<int>(std::lround(n / 20.0)));
  const int first = (n - ratio * m) / 2,
            last = first + ratio * m; // small-lattice cells covered by the block
  ParticleCloud<D> cloud;
  for_each_index<D>(n, [&](const std::array<int, D>& index) {
    const bool in_block =
        std::all_of(index.begin(), index.end(), [&](int a) { return a >= first && a < last; });
    if (!in_block)
      cloud.add(ParticleKind::fluid, l0, 1000.0, cell_centre<D>(index, l0));
  });
  for_each_index<D>(m, [&](const std::array<int, D>& index) {
    Vec<D> x;
    for (int k = 0; k < D; ++k)
      x[k] = (first + ratio * (index[k] + 0.5)) * l0;
    cloud.add(ParticleKind::soil, ratio * l0, 2650.0, x);
  });
  return cloud;
}

} // namespace

template <int D>
std::vector<Arrangement<D>> arrangements(const Settings& s, int n, gsl_rng* rng) {
  const double l0 = s.box / n;
  std::vector<Arrangement<D>> out;
  out.push_back({"lattice", lattice<D>(n, l0), l0});
  for (const double a : s.jitter) {
    ParticleCloud<D> cloud = lattice<D>(n, l0);
    gsl_rng_set(rng, s.seed + static_cast<unsigned long>(n));
    for (auto& x : cloud.position)
      for (int k = 0; k < D; ++k)
        x[k] += gsl_ran_flat(rng, -a, a) * l0;
    std::ostringstream name;
    name << "jitter_" << a;
    out.push_back({name.str(), std::move(cloud), l0});
  }
  out.push_back({"two_size", two_size<D>(n, l0, static_cast<int>(std::lround(s.grain_ratio))), l0});
  return out;
}

template std::vector<Arrangement<2>> arrangements<2>(const Settings&, int, gsl_rng*);
template std::vector<Arrangement<3>> arrangements<3>(const Settings&, int, gsl_rng*);

} // namespace mpslab::operator_accuracy
