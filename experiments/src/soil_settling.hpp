// When does the soil come to rest (docs/method.md section 6): the soil kinetic energy, smoothed by
// a centred moving average over `window` seconds; the settle time at a threshold is the first time
// after which the smoothed energy stays below it to the end, and the run counts as settled only if
// it then stays below for at least `hold` seconds (2 windows) before the end: a dip at the last
// samples is not rest. Soil not settled is censored at the end (its settle time is the end). Two
// thresholds relative to the run's own peak (1 % and 5 %) and one absolute, the same for every
// model (absolute_settle_threshold, J per metre depth in 2-D).
#pragma once

#include <span>
#include <vector>

namespace mpslab {

constexpr double absolute_settle_threshold = 1e-3; // J/m

struct SettleTime {
  double time = 0.0;
  bool settled = false;
};

struct SettlingFigures {
  double peak = 0.0;
  double hold = 0.0; // s
  SettleTime relative_1pct, relative_5pct, absolute;
};

std::vector<double> moving_average(std::span<const double> t, std::span<const double> y,
                                   double window);
// The first time after which smooth stays below threshold; settled if that lasts >= hold.
SettleTime settle_time(std::span<const double> t, std::span<const double> smooth, double threshold,
                       double hold);
SettlingFigures settling_figures(std::span<const double> t, std::span<const double> energy,
                                 double window);

} // namespace mpslab
