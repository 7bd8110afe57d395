// Clipped linear spring-dashpot restitution and its inversion; formulas in restitution.hpp.
#include "methods/restitution.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mpslab {

namespace {

void check_restitution(double e) {
  if (!(e > 0.0 && e <= 1.0))
    throw std::invalid_argument("restitution must be in (0, 1], got " + std::to_string(e));
}

} // namespace

double textbook_damping_ratio(double restitution) {
  check_restitution(restitution);
  const double log_e = std::log(restitution);
  return -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

double clipped_restitution(double damping_ratio) {
  const double z = damping_ratio;
  if (!(z >= 0.0))
    throw std::invalid_argument("damping ratio must be >= 0");
  if (z < 1.0)
    return std::exp(-z * (std::numbers::pi - 2.0 * std::asin(z)) / std::sqrt(1.0 - z * z));
  if (z == 1.0)
    return std::exp(-2.0);
  return std::exp(-2.0 * z * std::acosh(z) / std::sqrt(z * z - 1.0));
}

double damping_ratio_for_restitution(double restitution) {
  check_restitution(restitution);
  if (restitution == 1.0)
    return 0.0;
  // e(zeta) decreases monotonically from 1 at zeta = 0 towards 0 (like (2 zeta)^-2 for large zeta).
  double lo = 0.0, hi = 1.0;
  while (clipped_restitution(hi) > restitution) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e12)
      throw std::invalid_argument("restitution too small to invert");
  }
  while (hi - lo > 1e-14 * hi) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi)
      break;
    (clipped_restitution(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace mpslab
