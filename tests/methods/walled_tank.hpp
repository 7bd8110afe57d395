// Test fixture for the step tests: a small tank 20 l0 wide (one wall layer of pressure unknowns
// on the floor and both sides, two dummy layers behind it, walls `rows` l0 high) holding water
// 10 l0 deep on the lattice, with one fluid-size soil particle (a group member, 2650 kg/m3) in
// place of the fluid particle of lattice column 10, row `soil_row`.
#pragma once

#include "operators/particle_cloud.hpp"

namespace mpslab::test {

inline ParticleCloud<2> walled_tank_with_soil_particle(double l0, int rows, int soil_row) {
  ParticleCloud<2> cloud;
  for (int j = -3; j < rows; ++j)
    for (int i = -3; i < 23; ++i) {
      if (j >= 0 && i >= 0 && i < 20)
        continue;
      const bool wall = j == -1 ? i >= -1 && i <= 20 : (i == -1 || i == 20) && j >= -1;
      cloud.add(wall ? ParticleKind::wall : ParticleKind::dummy, l0, 1000,
                Vec<2>((i + 0.5) * l0, (j + 0.5) * l0));
    }
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 20; ++i)
      if (i != 10 || j != soil_row)
        cloud.add(ParticleKind::fluid, l0, 1000, Vec<2>((i + 0.5) * l0, (j + 0.5) * l0));
  cloud.add(ParticleKind::soil, l0, 2650, Vec<2>(10.5 * l0, (soil_row + 0.5) * l0));
  return cloud;
}

} // namespace mpslab::test
