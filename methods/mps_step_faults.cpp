// The MPS step's fault checks (docs/method.md section 3.8): non-finite values stop the step,
// a fluid particle behind the first wall layer is a fault, and particles that left the domain (or
// the tank over the top of a wall) are removed and counted, or are a fault under escape = error.
#include "methods/mps_step.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace mpslab {
namespace {

// "(x, y)" or "(x, y, z)", each to 6 significant digits.
template <int D>
std::string format_position(const Vec<D>& x) {
  std::string out = "(";
  for (int d = 0; d < D; ++d)
    out += (d == 0 ? "" : ", ") + fmt::format("{:.6g}", x[d]);
  return out + ")";
}

} // namespace

template <int D>
void MpsStep<D>::check_finite(const ParticleCloud<D>& cloud, long step, double time) const {
  const std::size_t n = cloud.size();
  const std::size_t i = first_particle(n, [&](std::size_t k) {
    return !(cloud.position[k].allFinite() && cloud.velocity[k].allFinite() &&
             std::isfinite(cloud.pressure[k]));
  });
  if (i < n) {
    const char* quantity = !cloud.position[i].allFinite()      ? "position"
                           : !cloud.velocity[i].allFinite()    ? "velocity"
                           : !std::isfinite(cloud.pressure[i]) ? "pressure"
                                                               : nullptr;
    if (quantity)
      throw StepFault(fmt::format("step {} t = {:.6g} s: particle {} ({}) has a non-finite {}",
                                  step, time, i, to_string(cloud.kind[i]), quantity));
  }
}

template <int D>
std::size_t MpsStep<D>::remove_escaped(ParticleCloud<D>& cloud, long step, double time,
                                       std::size_t& reflected) {
  const TankBounds& t = settings_.tank;
  const double outer = t.wall_thickness + t.margin;
  const double l0 = settings_.operators.neighbours.l0;
  // Behind the first wall layer (below the top of the wall): past the inner face by more than one
  // spacing, i.e. half a spacing beyond the centres of the first row of wall particles. A splash
  // that dents the first layer (centre up to l0 past the face) is pushed back by the wall pressure
  // and is not a fault (the first check, half a spacing, stopped seed runs on dents of 0.503-0.6
  // l0 that the water-only runs survive).
  auto in_wall = [&](const Vec<D>& x) {
    const bool beside_walls = x.y() < t.height && x.y() > -t.wall_thickness;
    const bool between_xwalls = x.x() > -t.wall_thickness && x.x() < t.width + t.wall_thickness;
    bool in = (x.x() < -l0 && x.x() > -t.wall_thickness) ||
              (x.x() > t.width + l0 && x.x() < t.width + t.wall_thickness) ||
              (x.y() < -l0 && between_xwalls);
    if constexpr (D == 3) {
      // The side walls z = 0 and z = depth; the x walls and the floor span the same z range.
      const bool between_zwalls = x.z() > -t.wall_thickness && x.z() < t.depth + t.wall_thickness;
      in = (in && between_zwalls) ||
           (between_xwalls && ((x.z() < -l0 && x.z() > -t.wall_thickness) ||
                               (x.z() > t.depth + l0 && x.z() < t.depth + t.wall_thickness)));
    }
    return beside_walls && in;
  };
  // Left the domain, or left the tank over the top of a wall (above it and beyond its inner face:
  // from there it can only fall onto the wall or outside the tank).
  auto outside = [&](const Vec<D>& x) {
    bool beyond_face = x.x() < 0.0 || x.x() > t.width;
    bool beyond_domain =
        x.x() < -outer || x.x() > t.width + outer || x.y() < -outer || x.y() > t.height + t.margin;
    if constexpr (D == 3) {
      beyond_face = beyond_face || x.z() < 0.0 || x.z() > t.depth;
      beyond_domain = beyond_domain || x.z() < -outer || x.z() > t.depth + outer;
    }
    return (x.y() >= t.height && beyond_face) || beyond_domain;
  };
  // Under wall_penetration = reflect a fluid particle past the first wall row is put back first.
  reflected = 0;
  std::visit(
      [&](const auto& policy) {
        if constexpr (std::remove_cvref_t<decltype(policy)>::reflects)
          reflected = policy.apply(cloud, t, l0);
      },
      settings_.wall_penetration);
  // The first fluid particle in a wall or outside (a parallel scan; usually there is none).
  const std::size_t first = first_particle(cloud.size(), [&](std::size_t i) {
    return cloud.kind[i] == ParticleKind::fluid &&
           (in_wall(cloud.position[i]) || outside(cloud.position[i]));
  });
  if (first == cloud.size())
    return 0;
  std::vector<char> gone(cloud.size(), 0);
  std::size_t count = 0;
  for (std::size_t i = first; i < cloud.size(); ++i) {
    if (cloud.kind[i] != ParticleKind::fluid)
      continue;
    const Vec<D>& x = cloud.position[i];
    if (in_wall(x))
      throw StepFault(
          fmt::format("step {} t = {:.6g} s: fluid particle {} passed into a wall at {}", step,
                      time, i, format_position(x)));
    if (!outside(x))
      continue;
    if (std::visit([](const auto& e) { return e.fault; }, settings_.escape))
      throw StepFault(fmt::format("step {} t = {:.6g} s: fluid particle {} left the domain at {}",
                                  step, time, i, format_position(x)));
    gone[i] = 1;
    ++count;
  }
  cloud.remove_if(gone);
  remove_particles(gone);
  return count;
}

template class MpsStep<2>;
template class MpsStep<3>;

} // namespace mpslab
