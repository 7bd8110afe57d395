// Checks of a particle file against the run it starts (particle_file.hpp): a cloud with water,
// no two particles on one another (closer than half the smaller diameter), no fluid or soil
// particle inside a wall or outside the domain (the first step would stop or silently count it as
// escaped). Errors name the file and the line.
#include "experiments/src/particle_file.hpp"
#include "experiments/src/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace mpslab {

void check_particle_file(const ParticleCloud<2>& cloud, const std::vector<int>& lines,
                         const RunConfig& config, const std::string& path) {
  if (cloud.count(ParticleKind::fluid) == 0)
    throw ParticleFileError(fmt::format(
        "{}: no fluid particle ({} particles, none of kind fluid): expected water to simulate",
        path, cloud.size()));
  std::vector<std::size_t> order(cloud.size());
  std::iota(order.begin(), order.end(), 0);
  const auto& x = cloud.position;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(x[a].x(), x[a].y()) < std::pair(x[b].x(), x[b].y());
  });
  // Two particles closer than half the smaller diameter sit on one another: the kernel weight
  // re/r - 1 of the pair alone exceeds the whole reference number density. Grains among
  // themselves are the DEM's to check.
  const double reach = *std::max_element(cloud.diameter.begin(), cloud.diameter.end()) / 2;
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t m = k + 1; m < order.size() && x[order[m]].x() - x[order[k]].x() < reach;
         ++m) {
      const std::size_t a = order[k], b = order[m];
      if (cloud.kind[a] == ParticleKind::soil && cloud.kind[b] == ParticleKind::soil)
        continue; // overlapping grains: the DEM checks of the soil (methods/dem_validation.hpp)
      const double r = (x[a] - x[b]).norm();
      const double limit = std::min(cloud.diameter[a], cloud.diameter[b]) / 2;
      if (r >= limit)
        continue;
      const auto [first, second] = std::minmax(lines[a], lines[b]);
      const Vec<2>& p = lines[a] == second ? x[a] : x[b];
      if (r == 0)
        throw ParticleFileError(fmt::format("{}:{}: a particle at ({}, {}), the same point as line "
                                            "{}: expected distinct positions",
                                            path, second, p.x(), p.y(), first));
      throw ParticleFileError(fmt::format(
          "{}:{}: a particle at ({}, {}), {:.3g} m from the particle of line {}: expected "
          "particles at least half the smaller diameter ({:.3g} m) apart",
          path, second, p.x(), p.y(), r, first, limit));
    }
  // The fault and escape bounds of the step (methods/mps_step_faults.cpp); soil bodies move too,
  // and a grain's centre in a wall or outside the domain is as wrong as a fluid particle's.
  const auto& g = config.geometry;
  const double l0 = config.particles.l0;
  const double thickness = wall_layer_count(g, config.policies.re_lap) * l0;
  const double outer = thickness + g.domain_margin;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != ParticleKind::fluid && cloud.kind[i] != ParticleKind::soil)
      continue;
    const Vec<2>& p = x[i];
    const bool beside_walls = p.y() < g.tank_height && p.y() > -thickness;
    const bool in_wall =
        beside_walls && ((p.x() < -l0 && p.x() > -thickness) ||
                         (p.x() > g.tank_width + l0 && p.x() < g.tank_width + thickness) ||
                         (p.y() < -l0 && p.x() > -thickness && p.x() < g.tank_width + thickness));
    const bool over_wall = p.y() >= g.tank_height && (p.x() < 0.0 || p.x() > g.tank_width);
    const bool outside = over_wall || p.x() < -outer || p.x() > g.tank_width + outer ||
                         p.y() < -outer || p.y() > g.tank_height + g.domain_margin;
    if (in_wall || outside)
      throw ParticleFileError(fmt::format(
          "{}:{}: a {} particle at ({}, {}) {}: expected {} inside the tank (x from 0 to {} m, y "
          "from 0 to {} m, geometry.tank_width and tank_height)",
          path, lines[i], to_string(cloud.kind[i]), p.x(), p.y(),
          in_wall ? "inside a wall" : "outside the domain (it would count as escaped)",
          cloud.kind[i] == ParticleKind::fluid ? "fluid" : "soil", g.tank_width, g.tank_height));
  }
}

} // namespace mpslab
