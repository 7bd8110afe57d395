#include "experiments/src/scenario.hpp"

#include "experiments/src/particle_file.hpp"

#include <gsl/gsl_rng.h>

#include <cmath>
#include <filesystem>
#include <memory>

namespace mpslab {

std::vector<Vec<2>> soil_pile_centres(const SoilConfig& soil) {
  const double D = soil.diameter;
  const double p = soil.perturbation;
  const double spacing = D * (1.0 + 2.0 * p + 1e-4); // room for the perturbation, never an overlap
  const double pitch = spacing + soil.gap * D;       // centre to centre in a row and across rows
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(soil.seed));
  std::vector<Vec<2>> centres;
  for (std::size_t r = 0; r < soil.rows.size(); ++r) {
    const int n = soil.rows[r];
    const double y = soil.base_y + spacing / 2 + r * pitch * std::sqrt(3.0) / 2;
    for (int k = 0; k < n; ++k) {
      Vec<2> c(soil.centre_x + (k - (n - 1) / 2.0) * pitch, y);
      if (p > 0) {
        const double radius = p * D * std::sqrt(gsl_rng_uniform(rng.get()));
        const double angle = 2 * M_PI * gsl_rng_uniform(rng.get());
        c += radius * Vec<2>(std::cos(angle), std::sin(angle));
        c.y() = std::max(c.y(), soil.base_y + D / 2 * (1 + 1e-4)); // never into the floor
      }
      centres.push_back(c);
    }
  }
  return centres;
}

std::vector<Vec<2>> rigid_group_offsets(double diameter, double d) {
  // The points of a triangular lattice of spacing d (rows horizontal, one point at the centre)
  // within diameter/2 - d/2 of the centre, by hexagonal ring: ring k's points lie at least
  // k d sqrt(3)/2 from the centre, so the rings beyond radius / (d sqrt(3)/2) hold none.
  const double radius = 0.5 * (diameter - d) * (1 + 1e-9);
  const int rings = static_cast<int>(std::ceil(radius / (0.5 * std::sqrt(3.0) * d)));
  std::vector<Vec<2>> q{Vec<2>::Zero()};
  for (int ring = 1; ring <= rings; ++ring)
    for (int side = 0; side < 6; ++side) {
      const double a0 = side * M_PI / 3,
                   a1 = (side + 1) * M_PI / 3; // vertices at 0, 60, ...: flat bottom
      const Vec<2> v0 = ring * d * Vec<2>(std::cos(a0), std::sin(a0));
      const Vec<2> v1 = ring * d * Vec<2>(std::cos(a1), std::sin(a1));
      for (int s = 0; s < ring; ++s) {
        const Vec<2> p = v0 + (v1 - v0) * (static_cast<double>(s) / ring);
        if (p.norm() <= radius)
          q.push_back(p);
      }
    }
  return q;
}

void add_soil(ParticleCloud<2>& cloud, const SoilConfig& soil) {
  if (soil.model == "none")
    return;
  const auto centres = soil_pile_centres(soil);
  const auto offsets = rigid_group_offsets(soil.diameter, soil.member_diameter);
  // A group of the bottom row is lowered onto the grain's footprint: its lowest members' base on
  // the grain's (base_y above the floor).
  double lowest = 0.0;
  for (const auto& q : offsets)
    lowest = std::min(lowest, q.y());
  const double drop = soil.diameter / 2 - (-lowest + soil.member_diameter / 2);
  for (std::size_t g = 0; g < centres.size(); ++g) {
    if (soil.model == "grains") {
      cloud.add(ParticleKind::soil, soil.diameter, soil.density, centres[g]);
    } else {
      const bool bottom_row = centres[g].y() - soil.base_y < soil.diameter;
      const Vec<2> c = centres[g] - Vec<2>(0, bottom_row ? drop : 0.0);
      for (const auto& q : offsets)
        cloud.add(ParticleKind::soil, soil.member_diameter, soil.density, c + q, Vec<2>::Zero(),
                  static_cast<int>(g));
    }
  }
}

ParticleCloud<2> build_scenario(const RunConfig& c) {
  if (!c.particles.file.empty()) {
    namespace fs = std::filesystem;
    fs::path file = c.particles.file;
    if (file.is_relative())
      file = fs::path(c.source_path).parent_path() / file;
    std::vector<int> lines;
    ParticleCloud<2> cloud = read_particle_file(file.string(), &lines);
    check_particle_file(cloud, lines, c, file.string());
    return cloud;
  }
  ParticleCloud<2> cloud;
  const Vec<2> tank(c.geometry.tank_width, c.geometry.tank_height);
  add_tank(cloud, tank_shape(tank, c.geometry, c.policies.re_lap), c.particles.l0, c.fluid.density);
  add_soil(cloud, c.soil);
  add_water_column(cloud, Vec<2>(c.geometry.column_width, c.geometry.column_height), c.particles.l0,
                   c.fluid.density);
  remove_fluid_overlapping_soil(cloud);
  return cloud;
}

} // namespace mpslab
