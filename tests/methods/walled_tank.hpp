// Test fixture for the step tests: a small tank 20 l0 wide (one wall layer of pressure unknowns
// on the floor and both sides, two dummy layers behind it, walls `rows` l0 high) holding water
// 10 l0 deep on the lattice, with one fluid-size soil particle (a group member, 2650 kg/m3) in
// place of the fluid particle of lattice column 10, row `soil_row`; and the EMPS step settings for
// that tank (`rows` = 14).
#pragma once

#include "methods/mps_step.hpp"
#include "operators/particle_cloud.hpp"

#include <string>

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

// Toyota & Kobayashi's EMPS operators (averaged radius, length-ratio weight, directional gradient
// and divergence, area surface, divergence constraint) with the given Laplacian and solver at
// tolerance 1e-11, for the tank above with walls 14 l0 high.
inline MpsSettings emps_tank_settings(double l0, const LaplacianPolicy& laplacian,
                                      const std::string& solver) {
  MpsSettings s;
  s.operators.neighbours = NeighbourParams{2.1, 3.1, l0};
  s.operators.radius = AveragedRadius{};
  s.operators.weight = LengthRatioWeight{};
  s.operators.gradient = DirectionalGradient{};
  s.operators.divergence = DirectionalDivergence{};
  s.operators.laplacian = laplacian;
  s.operators.free_surface = AreaSurface{};
  s.constraint = DivergenceConstraint{};
  s.solver.name = solver;
  s.solver.tolerance = 1e-11;
  s.tank = TankBounds{20 * l0, 14 * l0, 3 * l0, 2 * l0};
  return s;
}

} // namespace mpslab::test
