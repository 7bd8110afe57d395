// The MPS step's fault checks (issue 8; method.md section 3): non-finite values stop the step, a
// fluid particle behind the first wall layer is a fault, and particles that left the domain (or
// the tank over the top of a wall) are removed and counted, or are a fault under escape = error.
#include "methods/mps_step.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mpslab {

void MpsStep::check_finite(const ParticleCloud<2>& cloud, long step, double time) const {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const char* quantity = !cloud.position[i].allFinite()      ? "position"
                           : !cloud.velocity[i].allFinite()    ? "velocity"
                           : !std::isfinite(cloud.pressure[i]) ? "pressure"
                                                               : nullptr;
    if (quantity)
      throw StepFault(fmt::format("step {} t = {:.6g} s: particle {} ({}) has a non-finite {}",
                                  step, time, i, to_string(cloud.kind[i]), quantity));
  }
}

std::size_t MpsStep::remove_escaped(ParticleCloud<2>& cloud, long step, double time) {
  const TankBounds& t = settings_.tank;
  const double outer = t.wall_thickness + t.margin;
  const double l0 = settings_.operators.neighbours.l0;
  std::vector<char> gone(cloud.size(), 0);
  std::size_t count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != ParticleKind::fluid)
      continue;
    const Vec<2>& x = cloud.position[i];
    const bool beside_walls = x.y() < t.height && x.y() > -t.wall_thickness;
    // Behind the first wall layer (below the top of the wall): past the inner face by more than
    // one spacing, i.e. half a spacing beyond the centres of the first row of wall particles. A
    // splash that dents the first layer (centre up to l0 past the face) is pushed back by the wall
    // pressure and is not a fault (the first check, half a spacing, stopped seed runs on dents of
    // 0.503-0.6 l0 that the water-only runs survive).
    const bool in_wall =
        beside_walls &&
        ((x.x() < -l0 && x.x() > -t.wall_thickness) ||
         (x.x() > t.width + l0 && x.x() < t.width + t.wall_thickness) ||
         (x.y() < -l0 && x.x() > -t.wall_thickness && x.x() < t.width + t.wall_thickness));
    if (in_wall)
      throw StepFault(fmt::format(
          "step {} t = {:.6g} s: fluid particle {} passed into a wall at ({:.6g}, {:.6g})", step,
          time, i, x.x(), x.y()));
    // Left the domain, or left the tank over the top of a wall (above it and beyond its inner
    // face: from there it can only fall onto the wall or outside the tank).
    const bool over_wall = x.y() >= t.height && (x.x() < 0.0 || x.x() > t.width);
    const bool outside = over_wall || x.x() < -outer || x.x() > t.width + outer || x.y() < -outer ||
                         x.y() > t.height + t.margin;
    if (!outside)
      continue;
    if (std::visit([](const auto& e) { return e.fault; }, settings_.escape))
      throw StepFault(
          fmt::format("step {} t = {:.6g} s: fluid particle {} left the domain at ({:.6g}, {:.6g})",
                      step, time, i, x.x(), x.y()));
    gone[i] = 1;
    ++count;
  }
  if (count) {
    cloud.remove_if(gone);
    remove_particles(gone);
  }
  return count;
}

} // namespace mpslab
