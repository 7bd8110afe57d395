// Dimension-generic scenario builders (method.md sections 1 and 6): a rectangular tank with wall
// and dummy layers and a fluid column on a square (2D) or cubic (3D) lattice of spacing l0.
// Templated on D so that 3D needs no rewrite (issue 2); the runner and the MPS step stay 2D and use
// D = 2.
//
// Axes: x is the width, y is up (gravity along -y), z is the depth in 3D. Inner tank faces at x =
// 0, x = W, y = 0 and, in 3D, z = 0, z = Depth; the top is open. Lattice sites are l0 apart with
// the first fluid centre at (l0/2, l0/2[, l0/2]); wall and dummy sites continue that lattice behind
// each face (the sites behind a far face x = W start at W + l0/2). W and Depth should be multiples
// of l0: otherwise the last interior site and the far wall are between 0.5 l0 and 1.5 l0 apart.
#pragma once

#include "experiments/src/config.hpp"
#include "operators/particle_cloud.hpp"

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

} // namespace mpslab
