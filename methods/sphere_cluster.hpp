// A rigid group standing for one sphere in 3-D, beside the 2-D hexagonal cluster (hex_cluster.hpp)
// and the triangular-lattice cut of experiments/src/scenario.cpp (rigid_group_offsets): the points
// of a cubic lattice of spacing l (one point at the centre) whose members, spheres of diameter l,
// lie inside the sphere of diameter D, i.e. the lattice points within (D - l)/2 of its centre.
// For D = 5 l these are the points (i, j, k) l with i^2 + j^2 + k^2 <= 4: 1 + 6 + 12 + 8 + 6 = 33
// members (shells |q|^2 = 0, 1, 2, 3, 4 l^2). Their volume is 33 l^3 as lattice cells (50.4 % of
// the sphere's pi/6 D^3 = 65.4 l^3) and 33 pi/6 l^3 as spheres (26.4 %); tests/methods/
// test_sphere_cluster.cpp.
#pragma once

#include "operators/particle_cloud.hpp"
#include "operators/vec.hpp"

#include <cmath>
#include <vector>

namespace mpslab {

// Member centres relative to the sphere's centre, layer by layer from the bottom (y up), rows along
// x within a layer.
inline std::vector<Vec<3>> sphere_cluster_offsets(double diameter, double spacing) {
  const double radius = 0.5 * (diameter - spacing) * (1 + 1e-9); // round-off at the shell's edge
  const int n = static_cast<int>(std::floor(radius / spacing));
  std::vector<Vec<3>> offsets;
  for (int k = -n; k <= n; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        const Vec<3> q = spacing * Vec<3>(i, k, j);
        if (q.norm() <= radius)
          offsets.push_back(q);
      }
  return offsets;
}

// Adds the members of a sphere of diameter `diameter` as soil particles of one rigid group
// (members of diameter `spacing` and the given density); returns the index of the first.
inline std::size_t add_sphere_cluster(ParticleCloud<3>& cloud, const Vec<3>& centre,
                                      double diameter, double spacing, double density, int group,
                                      const Vec<3>& velocity = Vec<3>::Zero()) {
  const std::size_t first = cloud.size();
  for (const Vec<3>& q : sphere_cluster_offsets(diameter, spacing))
    cloud.add(ParticleKind::soil, spacing, density, centre + q, velocity, group);
  return first;
}

} // namespace mpslab
