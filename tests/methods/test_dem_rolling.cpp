// Optional rolling resistance (dem_contacts.hpp): a disc rolling without slipping on the floor
// against the capped rolling torque M = mu_r R m g decelerates at 2 mu_r g / 3 (m dv/dt = f, I
// d(omega)/dt = R f + M, v = -omega R, I = m R^2 / 2) and stops at t = 3 v0 / (2 mu_r g); off by
// default it keeps rolling.
#include "methods/soil_integrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, g = 9.81, v0 = 0.2;

struct RollingDisc {
  ParticleCloud<2> cloud;
  DemParameters params;
};

RollingDisc rolling_disc(double rolling_friction) {
  RollingDisc disc;
  disc.params.soil_wall.rolling_friction = rolling_friction;
  disc.params.initial_overlap_tolerance = 1e-3;
  const double rest = rho * L * L * g / disc.params.soil_wall.normal_stiffness;
  disc.cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.1, 0.5 * L - rest), Vec<2>(v0, 0.0));
  disc.cloud.angular_velocity[0] = -v0 / (0.5 * L);
  return disc;
}

} // namespace

TEST_CASE("rolling resistance decelerates a rolling disc at 2 mu_r g / 3", "[dem][rolling]") {
  const double mu_r = 0.1, deceleration = 2.0 * mu_r * g / 3.0, t_stop = v0 / deceleration;
  RollingDisc disc = rolling_disc(mu_r);
  SoilIntegrator soil(disc.cloud, disc.params, 10.0);
  const std::vector<Vec<2>> gravity(1, Vec<2>(0.0, -g));
  double t = 0.0;
  while (t < 0.5 * t_stop) {
    soil.advance(disc.cloud, gravity, 1e-3);
    t += 1e-3;
  }
  CHECK(disc.cloud.velocity[0].x() == Approx(v0 - deceleration * t).epsilon(2e-3));
  while (t < 1.5 * t_stop) {
    soil.advance(disc.cloud, gravity, 1e-3);
    t += 1e-3;
  }
  WARN("rolling resistance mu_r = " << mu_r << ": u = " << disc.cloud.velocity[0].x()
                                    << " m/s at 1.5 t_stop (theory: at rest since " << t_stop
                                    << " s)");
  CHECK(std::abs(disc.cloud.velocity[0].x()) < 1e-3 * v0);
  CHECK(std::abs(disc.cloud.angular_velocity[0]) < 1e-3 * v0 / (0.5 * L));
}

TEST_CASE("without rolling resistance a rolling disc keeps rolling", "[dem][rolling]") {
  RollingDisc disc = rolling_disc(0.0);
  SoilIntegrator soil(disc.cloud, disc.params, 10.0);
  const std::vector<Vec<2>> gravity(1, Vec<2>(0.0, -g));
  for (int step = 0; step < 300; ++step)
    soil.advance(disc.cloud, gravity, 1e-3);
  CHECK(disc.cloud.velocity[0].x() == Approx(v0).epsilon(1e-6));
}
