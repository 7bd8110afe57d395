// A fluid particle that passes the first particle row of a tank wall (docs/method.md section 3.8).
// The walls are particles; the collision model and the wall pressure keep fluid out of them, but a
// fluid particle squeezed between a soil particle and the floor, or thrown at a wall, can be
// carried past the first row within one step. Behind the row it is caught between the rows (the
// collision bounces it off both) and the run is stopped as faulty once its centre is more than
// one spacing l0 past the wall's inner face.
//   fault    nothing is done; the fault check stops the run (the textbook's and MPS-Basic's
//            behaviour: walls of particles only).
//   reflect  a fluid centre beyond the centre line of the first wall row, x_row = face - l0/2
//            outward, is mirrored back across it, x' = 2 x_row - x, and its outward normal
//            velocity reversed and scaled by the restitution e, u_n' = -e u_n: the first row
//            acts as the impermeable plane of a reflective boundary (as in the mirror boundaries
//            of particle methods; Monaghan, Rep. Prog. Phys. 68 (2005) 1703, section 5.1), for
//            the rectangular tank's walls (x = 0, x = W, the floor y = 0, and in 3-D z = 0 and
//            z = depth). The open top is untouched.
#pragma once

#include "methods/tank_bounds.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/policy_parameter.hpp"

#include <array>
#include <cstddef>
#include <string_view>

namespace mpslab {

struct WallPenetrationFault {
  static constexpr std::string_view name = "fault";
  static constexpr std::string_view description =
      "a fluid particle more than l0 behind a wall's inner face stops the run";
  static constexpr bool reflects = false;
};

struct WallReflection {
  static constexpr std::string_view name = "reflect";
  static constexpr std::string_view description =
      "a fluid particle past the first wall row's centre line is mirrored back across it, its "
      "normal velocity reversed times e (Monaghan 2005)";
  static constexpr bool reflects = true;
  double restitution = 0.2;
  static constexpr auto parameters() {
    return std::array{PolicyParameter<WallReflection>{
        "wall_restitution", &WallReflection::restitution, 0.0, 1.0, false,
        "restitution e of a fluid particle reflected at the first wall row"}};
  }

  // Tank inner faces x = 0, x = width, y = 0 (and z = 0, z = depth in 3-D); walls up to height,
  // wall_thickness thick. Only a particle inside a wall is reflected (one outside the tank, fallen
  // over a wall, is the escape rule's). Returns the number of fluid particles reflected.
  template <int D>
  std::size_t apply(ParticleCloud<D>& cloud, const TankBounds& tank, double l0) const {
    const double width = tank.width, height = tank.height, wall_thickness = tank.wall_thickness;
    const double left = -0.5 * l0, right = width + 0.5 * l0, floor = -0.5 * l0;
    const double front = -0.5 * l0, back = tank.depth + 0.5 * l0;
    std::size_t reflected = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.kind[i] != ParticleKind::fluid)
        continue;
      Vec<D>& x = cloud.position[i];
      Vec<D>& u = cloud.velocity[i];
      bool within_walls = x.x() > -wall_thickness && x.x() < width + wall_thickness;
      if constexpr (D == 3)
        within_walls =
            within_walls && x.z() > -wall_thickness && x.z() < tank.depth + wall_thickness;
      if (x.y() >= height || !within_walls || x.y() < -wall_thickness)
        continue; // over the top of a wall, or outside the tank: the escape rule's
      bool hit = false;
      if (x.x() < left) {
        x.x() = 2 * left - x.x();
        u.x() = u.x() < 0 ? -restitution * u.x() : u.x();
        hit = true;
      } else if (x.x() > right) {
        x.x() = 2 * right - x.x();
        u.x() = u.x() > 0 ? -restitution * u.x() : u.x();
        hit = true;
      }
      if (x.y() < floor) {
        x.y() = 2 * floor - x.y();
        u.y() = u.y() < 0 ? -restitution * u.y() : u.y();
        hit = true;
      }
      if constexpr (D == 3) {
        if (x.z() < front) {
          x.z() = 2 * front - x.z();
          u.z() = u.z() < 0 ? -restitution * u.z() : u.z();
          hit = true;
        } else if (x.z() > back) {
          x.z() = 2 * back - x.z();
          u.z() = u.z() > 0 ? -restitution * u.z() : u.z();
          hit = true;
        }
      }
      reflected += hit;
    }
    return reflected;
  }
};

} // namespace mpslab
