// A progress line (simulated time, steps, steps/s, ETA) on a terminal; silent when stderr is not a
// terminal.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace mpslab {

class Progress {
public:
  Progress(bool enabled, double end_time)
      : enabled_(enabled && isatty(STDERR_FILENO)), end_(end_time),
        start_(std::chrono::steady_clock::now()) {}

  void update(double t, long steps) {
    if (!enabled_)
      return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(250))
      return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = t > 0 ? elapsed * (end_ - t) / t : 0.0;
    std::fprintf(stderr, "\r  t = %.4f / %.4f s   %ld steps   %.1f steps/s   ETA %.0f s   ", t,
                 end_, steps, elapsed > 0 ? steps / elapsed : 0.0, eta);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_)
      std::fprintf(stderr, "\n");
  }

private:
  bool enabled_;
  double end_;
  std::chrono::steady_clock::time_point start_, last_{};
};

} // namespace mpslab
