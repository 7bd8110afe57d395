// Scenario builders (method.md sections 1 and 6): the tank and the water column (templated on the
// dimension, tank_builders.hpp) and a soil pile of hexagonally stacked grains, each grain
// optionally a rigid group of 19 members. Inner tank faces at x = 0, x = W, y = 0; open top; the
// first fluid centre at (l0/2, l0/2).
//
// The pile is 2D only: its config (rows of grains, bottom first, centred at centre_x) describes a
// plane stack, and a 3D pile would need its own description (layers of close-packed grains); the
// runner and the MPS step are 2D too, so build_scenario stays ParticleCloud<2>.
#pragma once

#include "experiments/src/config.hpp"
#include "experiments/src/tank_builders.hpp"
#include "operators/particle_cloud.hpp"

#include <vector>

namespace mpslab {

// Grain centres of a pile with the given rows (bottom first), centred at centre_x, resting on y =
// 0; each grain displaced by up to perturbation * diameter (seeded), spaced so that no two grains
// overlap.
std::vector<Vec<2>> soil_pile_centres(const SoilConfig& soil);

// The 19 members (1 + 6 + 12, hexagonal, flat side down) of a group spanning `span` corner to
// corner.
std::vector<Vec<2>> hexagonal_group_offsets(double member_diameter);

// Adds the pile as free grains or as rigid groups (group id = grain index) per soil.model.
void add_soil(ParticleCloud<2>& cloud, const SoilConfig& soil);

// The whole scenario of a config: from the particle file if one is given, else from the builders.
ParticleCloud<2> build_scenario(const RunConfig& config);

} // namespace mpslab
