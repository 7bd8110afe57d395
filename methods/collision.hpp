// Particle collision model of the textbook sample code (Koshizuka 2005, "Particle Method",
// Maruzen): a pair closer than d_c = (L_i + L_j)/2 - (1 - alpha_c) min(L_i, L_j) (alpha_c = 0.5:
// 0.5 L for equal sizes; a fluid-soil pair uses its own alpha_c_soil, default 0.5 too: at 0.5 a
// fluid centre may come to 2.5 l0 of a 5 l0 grain's centre and so into the pore of three touching
// grains, 2.89 l0 from their centres; 0.9 keeps it out; a fluid-wall or fluid-dummy pair uses
// alpha_c_wall, default 0.5: at 0.5 a fluid particle passing midway between two wall particles of
// one layer, 0.5 l0 from each, is never closer than d_c and so slips through the layer; above 0.5
// the layer is closed) that is approaching exchanges momentum
// along the line of centres with restitution e (0.2):
//   du_i = (1 + e) m_j / (m_i + m_j) ((u_j - u_i) . n) n,   n = r_ij / |r_ij|,  wall/dummy/soil j
//   of infinite mass.
// Only fluid particles are changed (soil-soil contact belongs to DEM, walls do not move); each
// fluid particle sums its own changes (no shared writes), then r*_i += dt du_i. Distances are taken
// at the current positions; the neighbour list only supplies the candidates (its skin covers the
// move since it was built).
#pragma once

#include "operators/policy_parameter.hpp"

#include "operators/neighbour_list.hpp"
#include "operators/particle_loop.hpp"

#include <cmath>
#include <string_view>
#include <vector>

namespace mpslab {

struct TextbookCollision {
  static constexpr std::string_view name = "on";
  static constexpr std::string_view description =
      "textbook collision, restitution 0.2, d_c = 0.5 L (Koshizuka 2005)";
  double restitution = 0.2;
  double alpha_c = 0.5;
  double alpha_c_soil = 0.5;
  double alpha_c_wall = 0.5;
  static constexpr auto parameters() {
    return std::array{
        PolicyParameter<TextbookCollision>{"collision_restitution", &TextbookCollision::restitution,
                                           0.0, 1.0, false, "restitution e of a colliding pair"},
        PolicyParameter<TextbookCollision>{
            "collision_ratio", &TextbookCollision::alpha_c, 0.0, 1.0, false,
            "alpha_c of fluid-fluid pairs: d_c = (L_i + L_j)/2 - (1 - alpha_c) min(L)"},
        PolicyParameter<TextbookCollision>{"collision_soil_ratio", &TextbookCollision::alpha_c_soil,
                                           0.0, 1.0, false, "alpha_c of fluid-soil pairs"},
        PolicyParameter<TextbookCollision>{"collision_wall_ratio", &TextbookCollision::alpha_c_wall,
                                           0.0, 1.0, false,
                                           "alpha_c of fluid-wall and fluid-dummy pairs"}};
  }

  // Returns the number of colliding pairs seen.
  template <int D>
  std::size_t apply(ParticleCloud<D>& cloud, const NeighbourList<D>& list, double dt) const {
    const std::size_t n = cloud.size();
    std::vector<Vec<D>> du(n, Vec<D>::Zero());
    std::vector<int> hits(n, 0);
    for_each_particle(n, [&](std::size_t i) {
      if (cloud.kind[i] != ParticleKind::fluid)
        return;
      const double m_i = cloud.mass(i);
      for (const auto& pair : list.of(i)) {
        const std::size_t j = pair.j;
        const double L_i = cloud.diameter[i], L_j = cloud.diameter[j];
        const ParticleKind kind_j = cloud.kind[j];
        const double alpha = kind_j == ParticleKind::soil    ? alpha_c_soil
                             : kind_j == ParticleKind::fluid ? alpha_c
                                                             : alpha_c_wall;
        const double d_c = 0.5 * (L_i + L_j) - (1.0 - alpha) * std::min(L_i, L_j);
        const Vec<D> r =
            cloud.position[j] - cloud.position[i]; // current positions, not the stored pair
        const double d2 = r.squaredNorm();
        if (d2 > d_c * d_c * (1.0 + 1e-12))
          continue; // far apart: no square root (the exact test follows)
        const double dist = std::sqrt(d2);
        if (dist >= d_c || dist <= 0.0)
          continue;
        const Vec<D> e = r / dist;
        const double approach = (cloud.velocity[j] - cloud.velocity[i]).dot(e);
        if (approach >= 0.0)
          continue;
        const double share =
            cloud.kind[j] == ParticleKind::fluid ? cloud.mass(j) / (m_i + cloud.mass(j)) : 1.0;
        du[i] += (1.0 + restitution) * share * approach * e;
        ++hits[i];
      }
    });
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!hits[i])
        continue;
      cloud.velocity[i] += du[i];
      cloud.position[i] += dt * du[i];
      total += hits[i];
    }
    return total;
  }
};

struct NoCollision {
  static constexpr std::string_view name = "off";
  static constexpr std::string_view description = "no collision model";
  template <int D>
  std::size_t apply(ParticleCloud<D>&, const NeighbourList<D>&, double) const {
    return 0;
  }
};

} // namespace mpslab
