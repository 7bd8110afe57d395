#include "experiments/src/dam_break_validation.hpp"

#include "experiments/src/json_text.hpp"
#include "experiments/src/metrics.hpp"
#include "experiments/src/reference_curve.hpp"
#include "experiments/src/run_record.hpp"

#include <algorithm>
#include <cmath>

namespace mpslab {
namespace {

// The front-speed window (in T) and the unshifted front-error window.
constexpr double speed_lo = 1.8, speed_hi = 3.3;
constexpr double front_lo = 0.84, front_hi = 3.33, max_shift = 0.3;

// One column of the rows in dimensionless form: (t * time_scale, row[column] / length_scale),
// finite values only.
void dimensionless(const std::vector<std::vector<double>>& rows, std::size_t column,
                   double time_scale, double length_scale, std::vector<double>& x,
                   std::vector<double>& y) {
  for (const auto& row : rows)
    if (column < row.size() && std::isfinite(row[column])) {
      x.push_back(row[series::t] * time_scale);
      y.push_back(row[column] / length_scale);
    }
}

} // namespace

double residual_height(const ParticleCloud<2>& cloud, double l0) {
  return fluid_extent_near_wall(cloud, 1, 0, l0);
}

double least_squares_slope(std::span<const double> x, std::span<const double> y, double lo,
                           double hi) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size() && k < y.size(); ++k)
    if (x[k] >= lo - 1e-12 && x[k] <= hi + 1e-12) {
      n += 1;
      sx += x[k];
      sy += y[k];
      sxx += x[k] * x[k];
      sxy += x[k] * y[k];
    }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : NAN;
}

void martin_moyce_validation(const RunConfig& config, const std::vector<std::vector<double>>& rows,
                             nlohmann::json& v) {
  const double a = config.geometry.column_width, g = config.gravity;
  if (!(a > 0) || !(g > 0))
    return;
  // The references were checked, and their paths made absolute, when the config was read; a file
  // changed since is reported here.
  if (!config.output.front_reference.empty())
    try {
      const ReferenceCurve ref = read_reference_curve(config.output.front_reference);
      std::vector<double> T, Z;
      dimensionless(rows, series::front_x, std::sqrt(2.0 * g / a), a, T, Z);
      const FrontComparison c = compare_front(T, Z, ref.x, ref.y, front_lo, front_hi, max_shift);
      v["martin_moyce_rms_rel_error"] = json_number(c.rms_rel_error);
      v["martin_moyce_best_shift"] = json_number(c.best_shift);
      v["martin_moyce_shifted_rms_rel_error"] = json_number(c.shifted_rms_rel_error);
      v["martin_moyce_points"] = c.points;
      // The speed only from a run that covers the whole window.
      const bool covered = !T.empty() && T.front() <= speed_lo && T.back() >= speed_hi;
      const double speed = covered ? least_squares_slope(T, Z, speed_lo, speed_hi) : NAN;
      const double reference = least_squares_slope(ref.x, ref.y, speed_lo, speed_hi);
      v["martin_moyce_front_speed"] = json_number(speed);
      v["martin_moyce_front_speed_reference"] = json_number(reference);
      v["martin_moyce_front_speed_rel_error"] = json_number((speed - reference) / reference);
    } catch (const ReferenceFileError& e) {
      v["martin_moyce_error"] = e.what();
    }
  if (!config.output.residual_reference.empty() && config.geometry.column_height > 0)
    try {
      const ReferenceCurve ref = read_reference_curve(config.output.residual_reference);
      std::vector<double> tau, H;
      dimensionless(rows, series::residual_height, std::sqrt(g / a), config.geometry.column_height,
                    tau, H);
      // No shift, on the reference points the run reaches.
      const double hi = tau.empty() ? -INFINITY : std::min(ref.x.back(), tau.back());
      const FrontComparison c = compare_front(tau, H, ref.x, ref.y, ref.x.front(), hi, 0.0);
      v["martin_moyce_residual_rms_rel_error"] = json_number(c.rms_rel_error);
      v["martin_moyce_residual_points"] = c.points;
    } catch (const ReferenceFileError& e) {
      v["martin_moyce_residual_error"] = e.what();
    }
}

} // namespace mpslab
