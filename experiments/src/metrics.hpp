// Scalar measurements of a run (what timeseries.csv and summary.json report).
#pragma once

#include "operators/particle_cloud.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace mpslab {

// The leading edge of the water on the floor: the largest centre x of fluid particles within 2 l0
// of the floor, plus l0/2, from the left wall's inner face (x = 0). NaN without such particles.
double front_position(const ParticleCloud<2>& cloud, double l0);

// The farthest fluid centre along axis `along` among fluid particles within 2 l0 of the wall at
// coordinate 0 of axis `across`, plus l0/2. NaN without such particles. front_position is
// (along x, across y); the residual column height at the left wall is (along y, across x).
double fluid_extent_near_wall(const ParticleCloud<2>& cloud, int along, int across, double l0);

// The spray measure: the fraction of fluid particles with no other fluid particle within `radius`
// (centre to centre; the step uses re_n l0). Real splash gives a few isolated drops; a noisy
// pressure field throws particles over the whole tank. 0 without fluid.
double isolated_fluid_fraction(const ParticleCloud<2>& cloud, double radius);

// Kinetic energy per unit depth (m = rho L^2) of the particles of one kind; soil adds rotation (I =
// m L^2 / 8).
double kinetic_energy(const ParticleCloud<2>& cloud, ParticleKind kind);

// MPS-weighted average pressure of the non-dummy particles within re_n l0 of a point (w = re_n l0 /
// r - 1; a particle exactly on the point counts with the weight of r = l0/2). NaN where there are
// none.
double probe_pressure(const ParticleCloud<2>& cloud, const Vec<2>& point, double radius, double l0);

struct FrontComparison {
  double rms_rel_error = NAN; // on the reference's T range within [t_lo, t_hi], no shift
  double best_shift = NAN;    // dT minimising the error within |dT| <= max_shift
  double shifted_rms_rel_error = NAN;
  int points = 0;
};

// Compares a computed front Z(T) (both dimensionless) against reference points by linear
// interpolation of the computed curve at each reference T in [T_lo, T_hi]; relative error (Z -
// Z_ref) / Z_ref, root-mean-square.
FrontComparison compare_front(std::span<const double> T, std::span<const double> Z,
                              std::span<const double> T_ref, std::span<const double> Z_ref,
                              double T_lo, double T_hi, double max_shift);

} // namespace mpslab
