#include "methods/simulation.hpp"

#include <chrono>

namespace mpslab {

Simulation::Simulation(ParticleCloud<2> cloud, const MpsSettings& settings,
                       const TimeStepSettings& time_step, std::unique_ptr<SoilIntegrator> soil)
    : cloud_(std::move(cloud)), soil_(std::move(soil)), step_(settings, cloud_),
      time_step_(time_step), l0_(settings.operators.neighbours.l0) {}

double Simulation::next_time_step(double until) const {
  const double dt = mpslab::next_time_step<2>(time_step_, cloud_.velocity, l0_);
  return until - time_ > 1e-12 ? step_to_output(dt, until - time_) : dt;
}

const StepReport& Simulation::advance(double dt) {
  last_ = step_.advance(cloud_, dt, steps_, time_);
  if (soil_) {
    const auto start = std::chrono::steady_clock::now();
    soil_->advance(cloud_, step_.hydrodynamic_acceleration(), dt);
    soil_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  time_ += dt;
  ++steps_;
  return last_;
}

void Simulation::advance_to(double end) {
  while (time_ < end - 1e-12)
    advance(next_time_step(end));
}

} // namespace mpslab
