// Tank and fluid-column builders for D = 2 and 3 (scenario.hpp). The 2D particle order is the
// one the 2D builders always had (side walls row by row from the bottom, innermost layer first,
// then the floor column by column), so 2D runs are unchanged.
#include "experiments/src/scenario.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mpslab {

namespace {

// One lattice axis of a tank: n interior sites l0/2 + i l0 < face; sites with i < 0 lie behind the
// face at 0, sites with i >= n behind the far face (from face + l0/2 on).
struct TankAxis {
  int n = 0;
  double face = 0;

  double coordinate(int i, double l0) const {
    if (i < 0)
      return -l0 / 2 - (-i - 1) * l0;
    return i < n ? l0 / 2 + i * l0 : face + l0 / 2 + (i - n) * l0;
  }
  // Layer behind a face (0 = next to it), or -1 inside.
  int layer(int i) const { return i < 0 ? -i - 1 : (i >= n ? i - n : -1); }
};

TankAxis axis_of(double face, double l0) {
  TankAxis axis{0, face};
  while (l0 / 2 + axis.n * l0 < face - 1e-9 * l0)
    ++axis.n;
  return axis;
}

} // namespace

int wall_layer_count(const GeometryConfig& g, double re_lap) {
  if (g.wall_thickness > 0)
    return std::max(g.wall_layers, static_cast<int>(std::ceil(g.wall_thickness - 1e-9)));
  return std::max(g.wall_layers, static_cast<int>(std::ceil(re_lap - 0.5 - 1e-9)));
}

template <int D>
void add_tank(ParticleCloud<D>& cloud, const TankShape<D>& tank, double l0, double density) {
  static_assert(D == 2 || D == 3);
  const int L = tank.layers;
  auto kind_of = [&](int layer) {
    return layer < tank.wall_layers ? ParticleKind::wall : ParticleKind::dummy;
  };
  // Horizontal axes x and (3D) z; in 2D the z axis is one site that is always inside.
  const TankAxis x_axis = axis_of(tank.inner.x(), l0);
  const TankAxis z_axis = D == 3 ? axis_of(tank.inner[D - 1], l0) : TankAxis{1, 0};
  const int z_pad = D == 3 ? L : 0;
  auto site = [&](int ix, int iz, double y) {
    Vec<D> x;
    x.x() = x_axis.coordinate(ix, l0);
    x.y() = y;
    if constexpr (D == 3)
      x.z() = z_axis.coordinate(iz, l0);
    return x;
  };
  // Visits the horizontal sites in x-major order with their layer (-1 = inside the tank).
  auto for_each_column = [&](auto&& visit) {
    for (int ix = -L; ix < x_axis.n + L; ++ix)
      for (int iz = -z_pad; iz < z_axis.n + z_pad; ++iz)
        visit(ix, iz, std::max(x_axis.layer(ix), z_axis.layer(iz)));
  };
  // Side walls from the bottom of the floor layers up to the tank top, innermost layer first.
  for (int j = -L;; ++j) {
    const double y = l0 / 2 + j * l0;
    if (y >= tank.inner.y())
      break;
    const int floor_layer = j < 0 ? -j - 1 : 0;
    for (int k = 0; k < L; ++k)
      for_each_column([&](int ix, int iz, int layer) {
        if (layer == k)
          cloud.add(kind_of(std::max(k, floor_layer)), l0, density, site(ix, iz, y));
      });
  }
  // Floor below the inside of the tank.
  for_each_column([&](int ix, int iz, int layer) {
    if (layer < 0)
      for (int k = 0; k < L; ++k)
        cloud.add(kind_of(k), l0, density, site(ix, iz, -l0 / 2 - k * l0));
  });
}

template <int D>
void add_water_column(ParticleCloud<D>& cloud, const Vec<D>& extent, double l0, double density) {
  std::array<int, D> n{};
  long total = 1;
  for (int a = 0; a < D; ++a) {
    n[a] = static_cast<int>(std::floor(extent[a] / l0 + 1e-6));
    total *= std::max(n[a], 0);
  }
  // Site index s -> lattice index per axis, x fastest.
  for (long s = 0; s < total; ++s) {
    Vec<D> x;
    long rest = s;
    for (int a = 0; a < D; ++a) {
      x[a] = l0 / 2 + static_cast<double>(rest % n[a]) * l0;
      rest /= n[a];
    }
    cloud.add(ParticleKind::fluid, l0, density, x);
  }
}

template <int D>
void remove_fluid_overlapping_soil(ParticleCloud<D>& cloud) {
  std::vector<char> remove(cloud.size(), 0);
  for (std::size_t s = 0; s < cloud.size(); ++s) {
    if (cloud.kind[s] != ParticleKind::soil)
      continue;
    for (std::size_t f = 0; f < cloud.size(); ++f)
      if (cloud.kind[f] == ParticleKind::fluid && (cloud.position[f] - cloud.position[s]).norm() <
                                                      0.5 * (cloud.diameter[f] + cloud.diameter[s]))
        remove[f] = 1;
  }
  cloud.remove_if(remove);
}

template void add_tank<2>(ParticleCloud<2>&, const TankShape<2>&, double, double);
template void add_tank<3>(ParticleCloud<3>&, const TankShape<3>&, double, double);
template void add_water_column<2>(ParticleCloud<2>&, const Vec<2>&, double, double);
template void add_water_column<3>(ParticleCloud<3>&, const Vec<3>&, double, double);
template void remove_fluid_overlapping_soil<2>(ParticleCloud<2>&);
template void remove_fluid_overlapping_soil<3>(ParticleCloud<3>&);

} // namespace mpslab
