// The uniform cell grid of one size class of the neighbour search (neighbour_search.hpp).
//
// Cells of side h = R_max / 2 (R_max: the class's largest pair radius) over the bounding box of
// the class's members, numbered with the first coordinate fastest; the members are stored in cell
// order (index, position, diameter side by side), so the cells of one row of the grid hold one
// contiguous run of members. A query point x with reach R scans, row by row (a row: all coordinates
// but the first fixed), only the cells of that row that the circle (sphere) |y - x| < R touches:
// in 2D about pi R^2 + 4 R h + h^2 (about 5 R^2) of area against 9 R^2 for 3 x 3 cells of side R.
#pragma once

#include "operators/vec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <span>
#include <stdexcept>
#include <vector>

namespace mpslab {

template <int D>
struct SizeClassGrid {
  double min_diameter = 0.0, max_diameter = 0.0;
  double cell = 0.0;
  Vec<D> origin;
  std::array<long, D> dims{};
  std::vector<std::uint32_t> start; // cell -> first member in cell order
  std::vector<std::uint32_t> index; // particle index, by cell, then by index
  std::vector<Vec<D>> point;        // its position
  std::vector<double> size;         // its diameter

  // The grid of the particles `members` (a non-empty list), for pair radii up to max_radius.
  SizeClassGrid(std::span<const Vec<D>> position, std::span<const double> diameter,
                const std::vector<std::uint32_t>& members, double max_radius) {
    Vec<D> lo = position[members.front()], hi = lo;
    min_diameter = max_diameter = diameter[members.front()];
    for (std::uint32_t i : members) {
      min_diameter = std::min(min_diameter, diameter[i]);
      max_diameter = std::max(max_diameter, diameter[i]);
      lo = lo.cwiseMin(position[i]);
      hi = hi.cwiseMax(position[i]);
    }
    if (!lo.allFinite() || !hi.allFinite())
      throw std::invalid_argument("neighbour search: non-finite particle position");
    cell = 0.5 * max_radius;
    if (!(cell > 0.0))
      throw std::invalid_argument("neighbour search: pair radius must be positive");
    // A cloud spread far apart (an escaped particle) must not make a huge dense grid: coarsen.
    auto cells_for = [&](double h) {
      double total = 1.0;
      for (int k = 0; k < D; ++k)
        total *= std::floor((hi[k] - lo[k]) / h) + 1.0;
      return total;
    };
    const double cap = 4.0 * static_cast<double>(members.size()) + 1024.0;
    while (cells_for(cell) > cap)
      cell *= 2.0;
    origin = lo;
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) {
      dims[k] = cell_of(hi[k], k) + 1;
      total *= static_cast<std::size_t>(dims[k]);
    }
    // Counting sort of the members by cell (stable: by index within a cell).
    std::vector<std::uint32_t> cell_id(members.size());
    start.assign(total + 1, 0);
    for (std::size_t s = 0; s < members.size(); ++s) {
      std::array<long, D> at;
      for (int k = 0; k < D; ++k)
        at[k] = std::min(dims[k] - 1, cell_of(position[members[s]][k], k));
      cell_id[s] = static_cast<std::uint32_t>(linear(at));
      ++start[cell_id[s] + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    index.resize(members.size());
    point.resize(members.size());
    size.resize(members.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t s = 0; s < members.size(); ++s) {
      const std::uint32_t at = fill[cell_id[s]]++;
      index[at] = members[s];
      point[at] = position[members[s]];
      size[at] = diameter[members[s]];
    }
  }

  std::size_t linear(const std::array<long, D>& cell_index) const {
    std::size_t id = 0;
    for (int k = D - 1; k >= 0; --k)
      id = id * static_cast<std::size_t>(dims[k]) + static_cast<std::size_t>(cell_index[k]);
    return id;
  }

  long cell_of(double x, int k) const { // floor((x - origin) / cell), without a libm call
    const double t = (x - origin[k]) / cell;
    const auto truncated = static_cast<long>(t);
    return truncated - static_cast<long>(t < static_cast<double>(truncated));
  }

  // Calls g(first, last) for each run [first, last) of members that can lie within `reach` of x.
  // The scan is padded by 1e-9 cells, so a member on a cell border is never missed; the caller
  // applies the exact distance test to each member of a run.
  template <class G>
  void for_each_run(const Vec<D>& x, double reach, G&& g) const {
    const double pad = 1e-9 * cell;
    reach += pad;
    std::array<long, D> lo, hi;
    for (int k = 0; k < D; ++k) {
      lo[k] = std::max(0L, cell_of(x[k] - reach, k));
      hi[k] = std::min(dims[k] - 1, cell_of(x[k] + reach, k));
      if (lo[k] > hi[k])
        return;
    }
    std::array<long, D> row = lo;
    while (true) {
      double gap2 = 0.0; // squared distance from x to the row, over the coordinates 1 .. D-1
      for (int k = 1; k < D; ++k) {
        const double below = origin[k] + static_cast<double>(row[k]) * cell - x[k];
        const double above = x[k] - (origin[k] + static_cast<double>(row[k] + 1) * cell);
        const double gap = std::max(0.0, std::max(below, above) - pad);
        gap2 += gap * gap;
      }
      if (gap2 < reach * reach) {
        const double half = std::sqrt(reach * reach - gap2) + pad;
        row[0] = std::max(lo[0], cell_of(x[0] - half, 0));
        const long last = std::min(hi[0], cell_of(x[0] + half, 0));
        if (row[0] <= last) {
          const std::size_t id = linear(row);
          g(start[id], start[id + static_cast<std::size_t>(last - row[0]) + 1]);
        }
      }
      int k = 1;
      for (; k < D && ++row[k] > hi[k]; ++k)
        row[k] = lo[k];
      if (k == D)
        return;
    }
  }
};

} // namespace mpslab
