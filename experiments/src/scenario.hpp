// Scenario builders (docs/method.md sections 1 and 6): a rectangular tank with wall and dummy
// layers and a fluid column on a square (2D) or cubic (3D) lattice of spacing l0, both templated on
// the dimension so that 3D needs no rewrite (tests/experiments/test_tank_builders.cpp); and a soil
// pile of hexagonally stacked grains, each grain optionally a rigid group of 19 members
// (scenario.cpp).
//
// Axes: x is the width, y is up (gravity along -y), z is the depth in 3D. Inner tank faces at x =
// 0, x = W, y = 0 and, in 3D, z = 0, z = Depth; the top is open. Lattice sites are l0 apart with
// the first fluid centre at (l0/2, l0/2[, l0/2]); wall and dummy sites continue that lattice behind
// each face (the sites behind a far face x = W start at W + l0/2). W and Depth should be multiples
// of l0: otherwise the last interior site and the far wall are between 0.5 l0 and 1.5 l0 apart.
//
// The pile is 2D only: its config (rows of grains, bottom first, centred at centre_x) describes a
// plane stack, and a 3D pile would need its own description (layers of close-packed grains); the
// runner and the MPS step are 2D too, so build_scenario stays ParticleCloud<2>.
#pragma once

#include "experiments/src/config.hpp"
#include "operators/particle_cloud.hpp"

#include <vector>

namespace mpslab {

template <int D>
struct TankShape {
  Vec<D> inner = Vec<D>::Zero(); // (W, H[, Depth]): inner faces at 0 and inner[a], open top at H
  int wall_layers = 2;           // layers of wall particles (pressure unknowns) next to each face
  int layers = 2;                // all layers behind each face: wall_layers, then dummies
};

// Number of wall + dummy layers behind each face: they cover the Laplacian reach re_lap l0 of the
// fluid particle next to the face (centre l0/2 from it), or the configured thickness (in l0) if
// given.
int wall_layer_count(const GeometryConfig& geometry, double re_lap);

// The tank of a config's geometry with the given inner extent (the config's tank_width and
// tank_height in 2D; a 3D caller adds the depth).
template <int D>
TankShape<D> tank_shape(const Vec<D>& inner, const GeometryConfig& geometry, double re_lap) {
  return {inner, geometry.wall_layers, wall_layer_count(geometry, re_lap)};
}

// Wall and dummy particles of diameter l0 behind the floor and the side faces, from the bottom of
// the floor layers up to the tank top; a site's layer is its largest distance (in layers) behind
// any face, and the first wall_layers layers are wall particles.
template <int D>
void add_tank(ParticleCloud<D>& cloud, const TankShape<D>& tank, double l0, double density);

// Fluid particles on the lattice of spacing l0 filling [0, extent] (floor(extent / l0) sites per
// axis), the first centre at l0/2 on every axis; x varies fastest, then y, then z.
template <int D>
void add_water_column(ParticleCloud<D>& cloud, const Vec<D>& extent, double l0, double density);

// Removes fluid particles that overlap a soil particle (centre closer than (L_s + L_f)/2).
template <int D>
void remove_fluid_overlapping_soil(ParticleCloud<D>& cloud);

extern template void add_tank<2>(ParticleCloud<2>&, const TankShape<2>&, double, double);
extern template void add_tank<3>(ParticleCloud<3>&, const TankShape<3>&, double, double);
extern template void add_water_column<2>(ParticleCloud<2>&, const Vec<2>&, double, double);
extern template void add_water_column<3>(ParticleCloud<3>&, const Vec<3>&, double, double);
extern template void remove_fluid_overlapping_soil<2>(ParticleCloud<2>&);
extern template void remove_fluid_overlapping_soil<3>(ParticleCloud<3>&);

// Grain centres of a pile with the given rows (bottom first), centred at centre_x, its lowest
// point base_y above the floor; neighbours in a row and in adjacent rows (triangular lattice) are
// gap * diameter apart; each grain displaced by up to perturbation * diameter (seeded), spaced so
// that no two grains overlap.
std::vector<Vec<2>> soil_pile_centres(const SoilConfig& soil);

// The members of a rigid group standing for a grain of `diameter`: the points of a triangular
// lattice of spacing member_diameter (rows horizontal, flat side down) whose members lie inside the
// grain, in rings about the centre. Members of diameter / 5: the 19 of 1 + 6 + 12, spanning the
// grain corner to corner; of diameter / 10: 73.
std::vector<Vec<2>> rigid_group_offsets(double diameter, double member_diameter);

// Adds the pile as free grains or as rigid groups (group id = grain index) per soil.model.
void add_soil(ParticleCloud<2>& cloud, const SoilConfig& soil);

// The whole scenario of a config: from the particle file if one is given, else from the builders.
ParticleCloud<2> build_scenario(const RunConfig& config);

} // namespace mpslab
