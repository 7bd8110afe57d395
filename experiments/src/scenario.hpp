// Scenario builders (method.md sections 1 and 6): a rectangular tank with wall and dummy layers, a
// water column on a square lattice, and a soil pile of hexagonally stacked grains, each grain
// optionally a rigid group of 19 members. Inner tank faces at x = 0, x = W, y = 0; open top; the
// first fluid centre at (l0/2, l0/2).
#pragma once

#include "experiments/src/config.hpp"
#include "operators/particle_cloud.hpp"

#include <vector>

namespace mpslab {

// Number of wall + dummy layers behind each face: they cover the Laplacian reach re_lap l0 of the
// fluid particle next to the face (centre l0/2 from it), or the configured thickness (in l0) if
// given.
int wall_layer_count(const GeometryConfig& geometry, double re_lap);

void add_tank(ParticleCloud<2>& cloud, const GeometryConfig& geometry, double l0, double re_lap,
              double wall_density);
void add_water_column(ParticleCloud<2>& cloud, double width, double height, double l0,
                      double density);

// Grain centres of a pile with the given rows (bottom first), centred at centre_x, resting on y =
// 0; each grain displaced by up to perturbation * diameter (seeded), spaced so that no two grains
// overlap.
std::vector<Vec<2>> soil_pile_centres(const SoilConfig& soil);

// The 19 members (1 + 6 + 12, hexagonal, flat side down) of a group spanning `span` corner to
// corner.
std::vector<Vec<2>> hexagonal_group_offsets(double member_diameter);

// Adds the pile as free grains or as rigid groups (group id = grain index) per soil.model.
void add_soil(ParticleCloud<2>& cloud, const SoilConfig& soil);

// Removes fluid particles that overlap a soil particle (centre closer than (L_s + L_f)/2).
void remove_fluid_overlapping_soil(ParticleCloud<2>& cloud);

// The whole scenario of a config: from the particle file if one is given, else from the builders.
ParticleCloud<2> build_scenario(const RunConfig& config);

} // namespace mpslab
