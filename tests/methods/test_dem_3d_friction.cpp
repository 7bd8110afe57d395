// Friction of a sphere on the floor in 3-D (docs/method.md section 4). Sliding: kinetic friction
// decelerates it at mu g and spins it up at 5 mu g / (2 R) (I = 2/5 m R^2) until it rolls without
// slipping at t* = 2 v0 / (7 mu g), from then on at v = 5 v0 / 7 along its first direction.
// Rolling resistance (Iwashita & Oda 1998 generalised): a sphere rolling without slipping against
// the capped rolling torque mu_r R m g decelerates at 5 mu_r g / 7 (m dv/dt = f, I d(omega)/dt =
// R f + M, v = omega R). The direction of motion is a diagonal of the floor, so that both
// horizontal components of the tangential spring and of the rolling angle work.
#include "methods/soil_integrator.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, g = 9.81, W = 10.0, depth = 10.0;
const Vec<3> direction = Vec<3>(1.0, 0.0, 1.0).normalized();
const Vec<3> up(0.0, 1.0, 0.0);

struct Sphere {
  ParticleCloud<3> cloud;
  DemParameters params;
};

// A sphere resting on the floor (at its equilibrium overlap) moving at v0 along `direction`,
// rolling if `rolling`, sliding without spin otherwise.
Sphere sphere_on_floor(double v0, bool rolling, double mu, double mu_r) {
  Sphere s;
  s.params.soil_wall.normal_stiffness = 1e6;
  s.params.soil_wall.friction = mu;
  s.params.soil_wall.rolling_friction = mu_r;
  s.params.initial_overlap_tolerance = 1e-3;
  const double m = rho * L * L * L;
  const double rest = m * g / s.params.soil_wall.normal_stiffness;
  s.cloud.add(ParticleKind::soil, L, rho, Vec<3>(1.0, 0.5 * L - rest, 1.0), v0 * direction);
  if (rolling) // v + omega x (R n) = 0 with n = -up: omega = (up x v) / R
    s.cloud.angular_velocity[0] = up.cross(v0 * direction) / (0.5 * L);
  return s;
}

double along(const Vec<3>& v) {
  return v.dot(direction);
}

} // namespace

TEST_CASE("3-D: a sphere sliding on the floor decelerates at mu g, then rolls at 5 v0 / 7",
          "[dem][dem3d][friction]") {
  const double mu = 0.5, v0 = 1.0, R = 0.5 * L;
  Sphere s = sphere_on_floor(v0, false, mu, 0.0);
  dem::SoilIntegrator<3> soil(s.cloud, s.params, W, depth);
  const std::vector<Vec<3>> gravity(1, -g * up);
  const double dt = 1e-3, t_roll = 2.0 * v0 / (7.0 * mu * g);
  double t = 0.0, t_rolling = -1.0, worst_deceleration = 0.0, worst_spin = 0.0;
  double u_previous = v0;
  while (t < 0.3 - 1e-12) {
    soil.advance(s.cloud, gravity, dt);
    t += dt;
    const Vec<3>& v = s.cloud.velocity[0];
    const Vec<3>& omega = s.cloud.angular_velocity[0];
    const Vec<3> slip = v + omega.cross(-R * up); // contact-point velocity
    if (t < 0.9 * t_roll) {
      worst_deceleration =
          std::max(worst_deceleration, std::abs((u_previous - along(v)) / dt / (mu * g) - 1.0));
      const Vec<3> expected_spin = up.cross(direction) * (2.5 * mu * g * t / R);
      worst_spin = std::max(worst_spin, (omega - expected_spin).norm() / expected_spin.norm());
    }
    if (t_rolling < 0.0 && slip.norm() < 1e-3 * v0)
      t_rolling = t;
    u_previous = along(v);
  }
  const Vec<3>& v = s.cloud.velocity[0];
  const double final_error = along(v) / (5.0 * v0 / 7.0) - 1.0;
  WARN("sliding sphere: worst deceleration error "
       << 100 * worst_deceleration << " %, worst spin-up error " << 100 * worst_spin
       << " %, rolling from t = " << t_rolling << " s (theory " << t_roll
       << " s), final speed error " << 100 * final_error << " %");
  CHECK(worst_deceleration < 0.01);
  CHECK(worst_spin < 0.01);
  CHECK(t_rolling == Approx(t_roll).margin(2 * dt));
  CHECK(std::abs(final_error) < 0.01);
  CHECK((v - along(v) * direction).norm() < 1e-6 * v0); // no sideways drift
  CHECK((v + s.cloud.angular_velocity[0].cross(-R * up)).norm() < 1e-3 * v0);
}

TEST_CASE("3-D: rolling resistance decelerates a rolling sphere at 5 mu_r g / 7",
          "[dem][dem3d][friction][rolling]") {
  const double v0 = 0.2, mu_r = 0.1;
  Sphere s = sphere_on_floor(v0, true, 0.5, mu_r);
  dem::SoilIntegrator<3> soil(s.cloud, s.params, W, depth);
  const std::vector<Vec<3>> gravity(1, -g * up);
  const double a = 5.0 * mu_r * g / 7.0, t_stop = v0 / a;
  const double dt = 1e-3;
  double t = 0.0, worst = 0.0;
  while (t < 0.8 * t_stop) {
    soil.advance(s.cloud, gravity, dt);
    t += dt;
    if (t > 0.05 * t_stop) // after the rolling spring has reached its cap
      worst = std::max(worst, std::abs(along(s.cloud.velocity[0]) - (v0 - a * t)) / v0);
  }
  WARN("rolling sphere: worst speed error " << 100 * worst
                                            << " % of v0 against v0 - 5 mu_r g t / 7");
  CHECK(worst < 0.01);
  // Without rolling resistance it keeps rolling.
  Sphere free = sphere_on_floor(v0, true, 0.5, 0.0);
  dem::SoilIntegrator<3> free_soil(free.cloud, free.params, W, depth);
  for (int step = 0; step < 100; ++step)
    free_soil.advance(free.cloud, gravity, dt);
  CHECK(along(free.cloud.velocity[0]) == Approx(v0).epsilon(1e-3));
}
