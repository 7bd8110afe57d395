// The unknowns of the PPE (ppe_system.hpp): the test of each particle is a parallel loop over its
// pairs, the numbering in particle order a serial pass over the flags, the lattice order a parallel
// pass for the bins and two serial counting-sort passes over the unknowns.
#include "methods/ppe_system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mpslab {
namespace {

// Sorts `order` (indices into key) stably by key, one counting pass: O(order + bins).
void sort_by_key(const std::vector<int>& key, int bins, std::vector<int>& order,
                 std::vector<int>& scratch, std::vector<int>& count) {
  count.assign(static_cast<std::size_t>(bins) + 1, 0);
  for (int k : order)
    ++count[key[k] + 1];
  for (int b = 0; b < bins; ++b)
    count[b + 1] += count[b];
  scratch.resize(order.size());
  for (int k : order)
    scratch[count[key[k]]++] = k;
  order.swap(scratch);
}

} // namespace

template <int D>
std::vector<int> order_in_lattice(const ParticleCloud<D>& cloud, std::span<const int> particles) {
  const std::size_t m = particles.size();
  std::vector<int> order(m), scratch, count;
  for (std::size_t k = 0; k < m; ++k)
    order[k] = static_cast<int>(k);
  if (m < 2)
    return order;
  double h = std::numeric_limits<double>::infinity();
  Vec<D> low = cloud.position[static_cast<std::size_t>(particles[0])], high = low;
  for (int i : particles) {
    const auto at = static_cast<std::size_t>(i);
    h = std::min(h, cloud.diameter[at]);
    low = low.cwiseMin(cloud.position[at]);
    high = high.cwiseMax(cloud.position[at]);
  }
  // Each particle's bin on every axis (a parallel loop: the floors are the costly part), then one
  // counting pass per axis: x, then (stably) y (and z), i.e. in 2-D particles of bins bottom-up,
  // each left to right; in 3-D slabs of z, each bottom-up. The
  // bins start half a width below the lowest centre, so a lattice of spacing h has its centres in
  // the middle of the bins, not on their edges.
  const double most_bins = 4.0 * static_cast<double>(m) + 16.0;
  std::array<double, D> origin{}, per_width{};
  std::array<int, D> bins{};
  for (int a = 0; a < D; ++a) {
    const double extent = high[a] - low[a];
    if (!std::isfinite(extent) || !(h > 0.0)) { // a blown-up cloud: one bin (the given order)
      origin[a] = 0.0;
      per_width[a] = 0.0;
      bins[a] = 1;
      continue;
    }
    const double width = std::max(h, extent / most_bins);
    origin[a] = low[a] - 0.5 * width;
    per_width[a] = 1.0 / width;
    bins[a] = static_cast<int>(std::floor((high[a] - origin[a]) * per_width[a])) + 1;
  }
  std::array<std::vector<int>, D> key;
  key.fill(std::vector<int>(m));
  for_each_particle(m, [&](std::size_t k) {
    const Vec<D>& x = cloud.position[static_cast<std::size_t>(particles[k])];
    for (int a = 0; a < D; ++a) {
      const double at = std::floor((x[a] - origin[a]) * per_width[a]);
      // (a NaN goes to bin 0)
      key[a][k] = !(at > 0.0) ? 0 : at >= bins[a] - 1 ? bins[a] - 1 : static_cast<int>(at);
    }
  });
  for (int a = 0; a < D; ++a)
    sort_by_key(key[a], bins[a], order, scratch, count);
  return order;
}

template <int D>
void number_ppe_unknowns(const ParticleCloud<D>& cloud, const NeighbourList<D>& list,
                         std::span<const char> surface, std::span<const char> face,
                         bool surface_unknowns, PpeSystem& system) {
  const std::size_t n = cloud.size();
  system.row_of.assign(n, -1);
  for_each_particle(n, [&](std::size_t i) {
    if (cloud.kind[i] == ParticleKind::dummy)
      return;
    if (surface[i] && (!surface_unknowns || (!face.empty() && face[i])))
      return;
    for (const auto& pair : list.of(i))
      if (ppe_pair_counted(cloud, face, i, pair)) {
        system.row_of[i] = 0; // an unknown; numbered below
        return;
      }
  });
  system.particle_of.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (system.row_of[i] == 0) {
      system.row_of[i] = static_cast<int>(system.particle_of.size());
      system.particle_of.push_back(static_cast<int>(i));
    }
  system.lattice_order = order_in_lattice(cloud, system.particle_of); // positions = rows
}

template std::vector<int> order_in_lattice<2>(const ParticleCloud<2>&, std::span<const int>);
template std::vector<int> order_in_lattice<3>(const ParticleCloud<3>&, std::span<const int>);
template void number_ppe_unknowns<2>(const ParticleCloud<2>&, const NeighbourList<2>&,
                                     std::span<const char>, std::span<const char>, bool,
                                     PpeSystem&);
template void number_ppe_unknowns<3>(const ParticleCloud<3>&, const NeighbourList<3>&,
                                     std::span<const char>, std::span<const char>, bool,
                                     PpeSystem&);

} // namespace mpslab
