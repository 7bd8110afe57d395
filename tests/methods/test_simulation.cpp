// The simulation object (methods/simulation.hpp) driven without files: its steps are the MPS step
// followed by the soil integrator's sub-steps, its clock lands on the time asked for, and the soil
// moves only through the integrator.
#include "methods/simulation.hpp"
#include "tests/methods/walled_tank.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;

namespace {

constexpr double l0 = 0.01;

MpsSettings tank_settings() {
  return test::emps_tank_settings(l0, InverseSquareLaplacian{}, "pcg_symmetrised_mic");
}

std::size_t soil_index(const ParticleCloud<2>& cloud) {
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::soil)
      return i;
  return cloud.size();
}

} // namespace

TEST_CASE("a simulation's step is the MPS step, then the soil's DEM sub-steps", "[simulation]") {
  const ParticleCloud<2> start = test::walled_tank_with_soil_particle(l0, 14, 4);
  const TimeStepSettings time_step{true, 0.2, 1e-3, 1e-3};
  Simulation simulation(start, tank_settings(), time_step,
                        std::make_unique<SoilIntegrator>(start, DemParameters{}, 20 * l0));
  simulation.advance_to(0.02);
  CHECK(simulation.time() == Approx(0.02).epsilon(1e-12));
  CHECK(simulation.steps() >= 20);

  // The same steps by hand, bit for bit: the Courant rule, landing on 0.02 s.
  ParticleCloud<2> cloud = start;
  MpsStep step(tank_settings(), cloud);
  SoilIntegrator soil(cloud, DemParameters{}, 20 * l0);
  double t = 0.0;
  for (long k = 0; k < simulation.steps(); ++k) {
    const double dt = step_to_output(next_time_step<2>(time_step, cloud.velocity, l0), 0.02 - t);
    step.advance(cloud, dt, k, t);
    soil.advance(cloud, step.hydrodynamic_acceleration(), dt);
    t += dt;
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    CHECK(simulation.cloud().position[i].x() == cloud.position[i].x());
    CHECK(simulation.cloud().position[i].y() == cloud.position[i].y());
  }
  // The soil particle (2.65 times the water's density) sinks through the integrator.
  const std::size_t k = soil_index(cloud);
  CHECK(simulation.cloud().velocity[k].y() < 0.0);
  CHECK(simulation.soil()->kinetic_energy() > 0.0);
}

TEST_CASE("without a soil integrator the soil stays where it is", "[simulation]") {
  const ParticleCloud<2> start = test::walled_tank_with_soil_particle(l0, 14, 4);
  Simulation simulation(start, tank_settings(), TimeStepSettings{});
  simulation.advance_to(0.01);
  const std::size_t k = soil_index(start);
  CHECK(simulation.cloud().position[k] == start.position[k]);
  CHECK(simulation.soil() == nullptr);
}

TEST_CASE("the next step lands on the time asked for without a sliver", "[simulation]") {
  const ParticleCloud<2> start = test::walled_tank_with_soil_particle(l0, 14, 4);
  Simulation simulation(start, tank_settings(), TimeStepSettings{true, 0.2, 1e-3, 1e-3});
  // Still water: the step is dt_max. 1.5 steps to go become two halves, not a step and a sliver.
  CHECK(simulation.next_time_step() == 1e-3);
  CHECK(simulation.next_time_step(1.5e-3) == Approx(0.75e-3));
  CHECK(simulation.next_time_step(0.4e-3) == Approx(0.4e-3));
  simulation.set_clock(2.0, 7);
  CHECK(simulation.next_time_step(2.0005) == Approx(0.5e-3));
  CHECK(simulation.steps() == 7);
}
