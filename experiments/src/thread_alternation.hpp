// The benchmark mode time.alternate_threads = B: with B > 0 and more than one OpenMP thread, the
// step loop runs blocks of B steps alternately on 1 thread and on all T threads, and times each
// step (MPS step and soil) on the thread count it ran on. summary.json timing.alternating then
// gives both costs per particle-step (in all and by phase) and their ratio over the same stretch
// of the same run.
//
// Why: on a shared machine the speed of a core drifts by 30 % and more within minutes, so two runs
// one after the other (1 thread, then T) compare two different machines. Blocks of a few tens of
// steps (a fraction of a second each) put both thread counts in every level the host goes through.
// The results stay a valid run (only the round-off of the dot products depends on the thread
// count); after a resume the figures count the resumed part only.
#pragma once

#include "methods/mps_step.hpp"

#include <nlohmann/json.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace mpslab {

class ThreadAlternation {
public:
  explicit ThreadAlternation(int block_steps)
      : block_(block_steps), threads_(omp_get_max_threads()) {}

  ThreadAlternation(const ThreadAlternation&) = delete;
  ThreadAlternation& operator=(const ThreadAlternation&) = delete;
  ~ThreadAlternation() { finish(); } // also on an early return or a fault

  bool active() const { return block_ > 0 && threads_ > 1; }

  // Before step number `step` (0, 1, ...): the thread count of its block; starts its clock and
  // notes the MPS step's phase clocks.
  void begin_step(long step, const PhaseTimes& phases) {
    if (!active())
      return;
    on_one_ = (step / block_) % 2 == 0;
    omp_set_num_threads(on_one_ ? 1 : threads_);
    phases_before_ = phases;
    start_ = std::chrono::steady_clock::now();
  }

  // After the step, with the particles it advanced.
  void end_step(long step, double particles, const PhaseTimes& phases) {
    if (!active())
      return;
    Share& share = on_one_ ? one_ : all_;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    share.neighbours += phases.neighbours - phases_before_.neighbours;
    share.surface += phases.surface - phases_before_.surface;
    share.shifting += phases.shifting - phases_before_.shifting;
    share.explicit_step += phases.explicit_step - phases_before_.explicit_step;
    share.collision += phases.collision - phases_before_.collision;
    share.assembly += phases.assembly - phases_before_.assembly;
    share.solve += phases.solve - phases_before_.solve;
    share.correction += phases.correction - phases_before_.correction;
    share.seconds += seconds;
    share.particle_steps += particles;
    ++share.steps;
    if (share.blocks.empty() || step % block_ == 0)
      share.blocks.push_back({0.0, 0.0});
    share.blocks.back().seconds += seconds;
    share.blocks.back().particle_steps += particles;
  }

  // Back to all threads (before the summary reads omp_get_max_threads); may be called again.
  void finish() const {
    if (active())
      omp_set_num_threads(threads_);
  }

  // {block_steps, threads, steps_1, steps_T, us_per_particle_step_1, ..._T, speedup (the ratio of
  // those two), pairs, speedup_median and its quartiles (of the ratios of each 1-thread block to
  // the T-thread block after it), block_us_1 and block_us_T (each block pair in run order)}; null
  // when the mode is off.
  nlohmann::json summary() const {
    if (!active())
      return nullptr;
    const double us_one = one_.us(), us_all = all_.us();
    std::vector<double> ratio;
    nlohmann::json block_us_1 = nlohmann::json::array(), block_us_T = nlohmann::json::array();
    for (std::size_t k = 0; k < std::min(one_.blocks.size(), all_.blocks.size()); ++k) {
      block_us_1.push_back(one_.blocks[k].us());
      block_us_T.push_back(all_.blocks[k].us());
      ratio.push_back(one_.blocks[k].us() / all_.blocks[k].us());
    }
    std::sort(ratio.begin(), ratio.end());
    auto quantile = [&](double q) {
      return ratio.empty() ? 0.0 : ratio[static_cast<std::size_t>(q * (ratio.size() - 1) + 0.5)];
    };
    return {{"block_steps", block_},
            {"threads", threads_},
            {"steps_1", one_.steps},
            {"steps_T", all_.steps},
            {"us_per_particle_step_1", us_one},
            {"us_per_particle_step_T", us_all},
            {"speedup", us_all > 0 ? us_one / us_all : 0.0},
            {"pairs", ratio.size()},
            {"speedup_median", quantile(0.5)},
            {"speedup_quartiles", {quantile(0.25), quantile(0.75)}},
            {"block_us_1", block_us_1},
            {"block_us_T", block_us_T},
            {"phases_1", one_.phase_us()},
            {"phases_T", all_.phase_us()}};
  }

private:
  struct Time {
    double seconds = 0.0, particle_steps = 0.0;
    double us() const { return particle_steps > 0 ? 1e6 * seconds / particle_steps : 0.0; }
  };
  struct Share : Time, PhaseTimes {
    long steps = 0;
    std::vector<Time> blocks; // each block's
    // Each phase in us per particle-step.
    nlohmann::json phase_us() const {
      const double to_us = particle_steps > 0 ? 1e6 / particle_steps : 0.0;
      return {{"neighbours", to_us * neighbours}, {"surface", to_us * surface},
              {"shifting", to_us * shifting},     {"explicit", to_us * explicit_step},
              {"collision", to_us * collision},   {"assembly", to_us * assembly},
              {"solve", to_us * solve},           {"correction", to_us * correction}};
    }
  };
  int block_;
  int threads_;
  bool on_one_ = false;
  std::chrono::steady_clock::time_point start_{};
  PhaseTimes phases_before_;
  Share one_, all_;
};

} // namespace mpslab
