// A coupled MPS-DEM simulation without files (docs/architecture.md "The simulation"): the particle
// cloud, the MPS step, the soil integrator when there is soil, the time and the step count, and
// the time-step choice. A test or a binding builds one from a cloud and its settings and calls
// advance(); experiments/src/runner.cpp adds the time series, snapshots, checkpoints and signals.
//
// One step (Toyota & Kobayashi, eqs. 1-2; docs/method.md sections 3-5): the MPS step moves the
// fluid and hands each soil particle its hydrodynamic acceleration; the soil integrator alone
// moves the soil, in DEM sub-steps over the same dt.
#pragma once

#include "methods/mps_step.hpp"
#include "methods/output_step.hpp"
#include "methods/soil_integrator.hpp"
#include "methods/time_step.hpp"

#include <limits>
#include <memory>

namespace mpslab {

class Simulation {
public:
  // `cloud` as it is at the release (a pile already settled); `soil` was built on it, or is null
  // when there is no soil. Throws what MpsStep's constructor throws (policies the particles do not
  // admit).
  Simulation(ParticleCloud<2> cloud, const MpsSettings& settings, const TimeStepSettings& time_step,
             std::unique_ptr<SoilIntegrator> soil = nullptr);

  // The next step's size: the Courant rule capped by dt_max (or the fixed step), landing on
  // `until` without a sliver (output_step.hpp) when that comes first.
  double next_time_step(double until = std::numeric_limits<double>::infinity()) const;
  // One coupled step of dt; the time and the step count advance with it.
  const StepReport& advance(double dt);
  // Steps with next_time_step until `end`.
  void advance_to(double end);

  double time() const { return time_; }
  long steps() const { return steps_; }
  // The clock of a checkpoint being resumed.
  void set_clock(double time, long steps) {
    time_ = time;
    steps_ = steps;
  }
  const StepReport& last_step() const { return last_; }
  double soil_seconds() const { return soil_seconds_; } // wall time in the soil integrator

  ParticleCloud<2>& cloud() { return cloud_; }
  const ParticleCloud<2>& cloud() const { return cloud_; }
  MpsStep<2>& step() { return step_; }
  const MpsStep<2>& step() const { return step_; }
  SoilIntegrator* soil() { return soil_.get(); }
  const SoilIntegrator* soil() const { return soil_.get(); }

private:
  ParticleCloud<2> cloud_;
  std::unique_ptr<SoilIntegrator> soil_;
  MpsStep<2> step_; // built on cloud_: after it
  TimeStepSettings time_step_;
  double l0_;
  double time_ = 0.0;
  long steps_ = 0;
  StepReport last_;
  double soil_seconds_ = 0.0;
};

} // namespace mpslab
