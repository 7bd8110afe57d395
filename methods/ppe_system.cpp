// The unknowns of the PPE (ppe_system.hpp): the test of each particle is a parallel loop over its
// pairs, the numbering in particle order a serial pass over the flags.
#include "methods/ppe_system.hpp"

namespace mpslab {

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
}

} // namespace mpslab
