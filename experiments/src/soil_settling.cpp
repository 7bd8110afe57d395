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

SettlingFigures settling_figures(std::span<const double> t, std::span<const double> energy,
                                 double window) {
  SettlingFigures f;
  if (t.empty())
    return f;
  const auto smooth = moving_average(t, energy, window);
  f.peak = *std::max_element(smooth.begin(), smooth.end());
  auto settle = [&](double fraction, bool& settled) {
    std::size_t last_above = 0;
    bool any = false;
    for (std::size_t k = 0; k < smooth.size(); ++k)
      if (smooth[k] >= fraction * f.peak) {
        last_above = k;
        any = true;
      }
    settled = !any || last_above + 1 < smooth.size();
    if (!any)
      return t.front();
    return settled ? t[last_above + 1] : t.back();
  };
  bool settled_5 = false;
  f.settle_time_1pct = settle(0.01, f.settled);
  f.settle_time_5pct = settle(0.05, settled_5);
  return f;
}

} // namespace mpslab
