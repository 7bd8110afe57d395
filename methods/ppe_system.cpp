// The unknowns of the PPE (ppe_system.hpp): the test of each particle is a parallel loop over its
// pairs, the numbering in particle order a serial pass over the flags, the lattice order two
// serial counting-sort passes over the unknowns.
#include "methods/ppe_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpslab {
namespace {

// Sorts `rows` (particles) stably by the bin floor((x_a - origin) / width) of axis a, one
// counting pass: O(rows + bins).
void sort_by_bin(const ParticleCloud<2>& cloud, int a, double origin, double width, int bins,
                 std::vector<int>& rows, std::vector<int>& scratch, std::vector<int>& count) {
  const double per_width = 1.0 / width;
  auto bin = [&](int i) {
    const double at =
        std::floor((cloud.position[static_cast<std::size_t>(i)][a] - origin) * per_width);
    return static_cast<int>(std::clamp(at, 0.0, static_cast<double>(bins - 1)));
  };
  count.assign(static_cast<std::size_t>(bins) + 1, 0);
  for (int i : rows)
    ++count[bin(i) + 1];
  for (int b = 0; b < bins; ++b)
    count[b + 1] += count[b];
  scratch.resize(rows.size());
  for (int i : rows)
    scratch[count[bin(i)]++] = i;
  rows.swap(scratch);
}

} // namespace

void order_in_lattice(const ParticleCloud<2>& cloud, std::vector<int>& rows) {
  if (rows.size() < 2)
    return;
  double h = std::numeric_limits<double>::infinity();
  Vec<2> low = cloud.position[static_cast<std::size_t>(rows[0])], high = low;
  for (int i : rows) {
    const auto at = static_cast<std::size_t>(i);
    h = std::min(h, cloud.diameter[at]);
    low = low.cwiseMin(cloud.position[at]);
    high = high.cwiseMax(cloud.position[at]);
  }
  std::vector<int> scratch, count;
  const double most_bins = 4.0 * static_cast<double>(rows.size()) + 16.0;
  for (int a : {0, 1}) { // x, then (stably) y: rows of bins bottom-up, each left to right
    // Bins from half a width below the lowest centre: a lattice of spacing h has its centres in
    // the middle of the bins, not on their edges.
    const double width = std::max(h, (high[a] - low[a]) / most_bins);
    const double origin = low[a] - 0.5 * width;
    const int bins = static_cast<int>(std::floor((high[a] - origin) / width)) + 1;
    sort_by_bin(cloud, a, origin, width, bins, rows, scratch, count);
  }
}

void number_ppe_unknowns(const ParticleCloud<2>& cloud, const NeighbourList<2>& list,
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
  system.lattice_order = system.particle_of;
  order_in_lattice(cloud, system.lattice_order);
  for (int& at : system.lattice_order)
    at = system.row_of[static_cast<std::size_t>(at)];
}

} // namespace mpslab
