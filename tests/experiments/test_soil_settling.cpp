// Settle times (experiments/src/soil_settling.hpp): the first time after which the smoothed soil
// energy stays below the threshold, counted as settled only when it stays there for the hold time;
// a dip at the last samples, or energy still above at the end, is censored at the end.
#include "experiments/src/soil_settling.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace mpslab;

namespace {

struct Series {
  std::vector<double> t, e;
};

// Samples every 0.01 s to `end` of e(t).
template <class F>
Series sampled(double end, F e) {
  Series s;
  for (int k = 0; k * 0.01 <= end + 1e-12; ++k) {
    s.t.push_back(k * 0.01);
    s.e.push_back(e(k * 0.01));
  }
  return s;
}

} // namespace

TEST_CASE("settling: an energy decaying from its peak settles where it crosses each threshold",
          "[settling]") {
  // e = exp(-(t - 1)/0.2) after a peak of 1 J/m at t = 1 s; no smoothing to speak of (1 sample).
  const Series s = sampled(5.0, [](double t) { return t < 1.0 ? t : std::exp(-(t - 1.0) / 0.2); });
  const SettlingFigures f = settling_figures(s.t, s.e, 0.01);
  CHECK(f.peak == Approx(1.0));
  CHECK(f.relative_1pct.settled);
  CHECK(f.relative_1pct.time == Approx(1.0 + 0.2 * std::log(100.0)).margin(0.011));
  CHECK(f.relative_5pct.time == Approx(1.0 + 0.2 * std::log(20.0)).margin(0.011));
  CHECK(f.absolute.settled);
  CHECK(f.absolute.time ==
        Approx(1.0 + 0.2 * std::log(1.0 / absolute_settle_threshold)).margin(0.011));
}

TEST_CASE("settling: a dip at the end, or energy above the threshold at the end, is censored",
          "[settling]") {
  // Moving until 4.95 s, then still: below the 1 % threshold for 0.05 s only, less than the hold.
  const Series dip = sampled(5.0, [](double t) { return t < 4.95 ? 0.5 : 0.0; });
  const SettlingFigures f = settling_figures(dip.t, dip.e, 0.1);
  CHECK_FALSE(f.relative_1pct.settled);
  CHECK(f.relative_1pct.time == 5.0);
  // The same stop at 4.5 s: 0.5 s below, longer than the hold (2 windows of 0.1 s).
  const Series rest = sampled(5.0, [](double t) { return t < 4.5 ? 0.5 : 0.0; });
  const SettlingFigures g = settling_figures(rest.t, rest.e, 0.1);
  CHECK(g.hold == Approx(0.2));
  CHECK(g.relative_1pct.settled);
  CHECK(g.relative_1pct.time == Approx(4.5 + 0.05).margin(0.011)); // the centred window's edge
  // Still moving at the end.
  const Series moving = sampled(5.0, [](double t) { return 0.2 + 0.1 * std::sin(t); });
  CHECK_FALSE(settling_figures(moving.t, moving.e, 0.1).absolute.settled);
}

TEST_CASE("settling: soil that never moves is settled from the start", "[settling]") {
  const Series still = sampled(1.0, [](double) { return 0.0; });
  const SettlingFigures f = settling_figures(still.t, still.e, 0.1);
  CHECK(f.relative_1pct.settled);
  CHECK(f.relative_1pct.time == 0.0);
}
