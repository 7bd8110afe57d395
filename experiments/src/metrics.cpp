#include "experiments/src/metrics.hpp"

#include "operators/neighbour_search.hpp"

#include <cmath>
#include <vector>

namespace mpslab {

double fluid_extent_near_wall(const ParticleCloud<2>& cloud, int along, int across, double l0) {
  double extent = -INFINITY;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::fluid && cloud.position[i][across] < 2.0 * l0)
      extent = std::max(extent, cloud.position[i][along]);
  return std::isfinite(extent) ? extent + 0.5 * l0 : NAN;
}

double front_position(const ParticleCloud<2>& cloud, double l0) {
  return fluid_extent_near_wall(cloud, 0, 1, l0);
}

double isolated_fluid_fraction(const ParticleCloud<2>& cloud, double radius) {
  std::vector<Vec<2>> fluid;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::fluid && cloud.position[i].allFinite())
      fluid.push_back(cloud.position[i]);
  if (fluid.empty())
    return 0.0;
  const std::vector<double> diameter(fluid.size(), 1.0);
  const auto within = [radius](double, double) { return radius; };
  const CellGridSearch<2, decltype(within)> search(fluid, diameter, within);
  std::size_t isolated = 0;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    bool alone = true;
    search.for_each_neighbour(i, [&](std::size_t, const Vec<2>&, double) { alone = false; });
    isolated += alone;
  }
  return static_cast<double>(isolated) / static_cast<double>(fluid.size());
}

double kinetic_energy(const ParticleCloud<2>& cloud, ParticleKind kind) {
  double e = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != kind)
      continue;
    const double m = cloud.mass(i);
    e += 0.5 * m * cloud.velocity[i].squaredNorm();
    if (kind == ParticleKind::soil && cloud.group[i] < 0) {
      const double L = cloud.diameter[i];
      e += 0.5 * (m * L * L / 8.0) * cloud.angular_velocity[i] * cloud.angular_velocity[i];
    }
  }
  return e;
}

double probe_pressure(const ParticleCloud<2>& cloud, const Vec<2>& point, double radius,
                      double l0) {
  double sum_w = 0.0, sum_wp = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] == ParticleKind::dummy)
      continue;
    const double r = std::max((cloud.position[i] - point).norm(), 0.5 * l0);
    if (r >= radius)
      continue;
    const double w = radius / r - 1.0;
    sum_w += w;
    sum_wp += w * cloud.pressure[i];
  }
  return sum_w > 0.0 ? sum_wp / sum_w : NAN;
}

namespace {

double interpolate(std::span<const double> x, std::span<const double> y, double at) {
  if (x.empty() || at < x.front() || at > x.back())
    return NAN;
  std::size_t k = 1;
  while (k < x.size() && x[k] < at)
    ++k;
  if (k == x.size())
    return y.back();
  const double s = x[k] > x[k - 1] ? (at - x[k - 1]) / (x[k] - x[k - 1]) : 0.0;
  return y[k - 1] + s * (y[k] - y[k - 1]);
}

double rms_error(std::span<const double> T, std::span<const double> Z,
                 std::span<const double> T_ref, std::span<const double> Z_ref, double lo, double hi,
                 double shift, int& points) {
  double sum = 0.0;
  points = 0;
  for (std::size_t k = 0; k < T_ref.size(); ++k) {
    if (T_ref[k] < lo - 1e-12 || T_ref[k] > hi + 1e-12)
      continue;
    const double z = interpolate(T, Z, T_ref[k] + shift);
    if (std::isnan(z))
      return NAN;
    sum += std::pow((z - Z_ref[k]) / Z_ref[k], 2);
    ++points;
  }
  return points ? std::sqrt(sum / points) : NAN;
}

} // namespace

FrontComparison compare_front(std::span<const double> T, std::span<const double> Z,
                              std::span<const double> T_ref, std::span<const double> Z_ref,
                              double lo, double hi, double max_shift) {
  FrontComparison c;
  c.rms_rel_error = rms_error(T, Z, T_ref, Z_ref, lo, hi, 0.0, c.points);
  double best = INFINITY;
  for (int k = -300; k <= 300; ++k) {
    const double shift = max_shift * k / 300.0;
    int points = 0;
    const double e = rms_error(T, Z, T_ref, Z_ref, lo, hi, shift, points);
    if (std::isfinite(e) && e < best) {
      best = e;
      c.best_shift = shift;
    }
  }
  if (std::isfinite(best))
    c.shifted_rms_rel_error = best;
  return c;
}

} // namespace mpslab
