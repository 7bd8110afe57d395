// Geometric free-surface reference: particle i is on the surface when it is a boundary vertex of
// the 2D alpha shape of all particle centres (every kind; alpha_shape.hpp, CGAL; Edelsbrunner,
// Kirkpatrick & Seidel 1983), with an empty-disc radius alpha_radius l0 (default 1.2 l0: above the
// l0 / sqrt(2) circumradius of a square lattice's Delaunay triangles, and holes wider than about
// 2.4 l0 stay open). Point centres only: the
// diameters are not used, so the ring of fluid around a large grain (whose centre is 3 l0 and more
// from them at a 5x grain) sits at a hole of about that size and may be flagged. 2D only; in 3D it
// throws std::invalid_argument.
#pragma once

#include "operators/alpha_shape.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/policy_parameter.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace mpslab {

struct AlphaShapeSurface {
  static constexpr std::string_view name = "alpha_shape";
  static constexpr std::string_view description =
      "boundary vertex of the 2D alpha shape of the particle centres, radius 1.2 l0 (CGAL; "
      "geometric reference)";
  double alpha_radius = 1.2; // in units of l0
  static constexpr auto parameters() {
    return std::array{PolicyParameter<AlphaShapeSurface>{
        "alpha_radius", &AlphaShapeSurface::alpha_radius, 0.71, 10.0, false,
        "radius of the empty disc, in l0 (above l0/sqrt(2), the lattice circumradius)"}};
  }
};

template <int D>
void detect_free_surface(const AlphaShapeSurface& policy, const ParticleCloud<D>& cloud,
                         const NeighbourList<D>& /*list*/, const ReferenceValues& ref,
                         std::type_identity_t<std::span<const double>> /*n*/,
                         std::type_identity_t<std::span<char>> surface) {
  if constexpr (D == 2) {
    const auto boundary = alpha_shape_boundary(cloud.position, policy.alpha_radius * ref.l0);
    for (std::size_t i = 0; i < boundary.size(); ++i)
      surface[i] = boundary[i];
  } else {
    throw std::invalid_argument("free surface test 'alpha_shape' is 2D only");
  }
}

} // namespace mpslab
