#include "experiments/src/soil_settling.hpp"

#include <algorithm>
#include <cmath>

namespace mpslab {

std::vector<double> moving_average(std::span<const double> t, std::span<const double> y,
                                   double window) {
  std::vector<double> out(y.size(), 0.0);
  std::size_t lo = 0, hi = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    while (hi < y.size() && t[hi] <= t[k] + window / 2)
      sum += y[hi++];
    while (t[lo] < t[k] - window / 2)
      sum -= y[lo++];
    out[k] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

SettleTime settle_time(std::span<const double> t, std::span<const double> smooth, double threshold,
                       double hold) {
  if (t.empty())
    return {};
  std::size_t first_below = smooth.size(); // of the final run of samples below the threshold
  while (first_below > 0 && smooth[first_below - 1] <= threshold)
    --first_below;
  if (first_below == smooth.size())
    return {t.back(), false}; // still above at the end
  const double time = t[first_below];
  return {time, t.back() - time >= hold};
}

SettlingFigures settling_figures(std::span<const double> t, std::span<const double> energy,
                                 double window) {
  SettlingFigures f;
  f.hold = 2 * window;
  if (t.empty())
    return f;
  const auto smooth = moving_average(t, energy, window);
  f.peak = *std::max_element(smooth.begin(), smooth.end());
  auto censored = [&](SettleTime s) { return s.settled ? s : SettleTime{t.back(), false}; };
  f.relative_1pct = censored(settle_time(t, smooth, 0.01 * f.peak, f.hold));
  f.relative_5pct = censored(settle_time(t, smooth, 0.05 * f.peak, f.hold));
  f.absolute = censored(settle_time(t, smooth, absolute_settle_threshold, f.hold));
  return f;
}

} // namespace mpslab
