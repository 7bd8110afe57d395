// Normal impact of spheres in 3-D (docs/method.md section 4): two 2.5 cm spheres meeting head-on
// along a diagonal of the box, and a sphere dropped on the floor, return the configured
// restitution e = v_out / v_in. As in 2-D (test_dem_impact.cpp) the contact can start anywhere
// within a step, so each e is run for 10 onset phases over one step and the worst case is asserted:
// within 1 % at dt_dem = t_c/50.
#include "methods/soil_integrator.hpp"
#include "tests/methods/dem_contact_run.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, v0 = 1.0, W = 1.0, depth = 0.8;

DemParameters frictionless(double e) {
  DemParameters p;
  p.soil_soil.restitution = p.soil_wall.restitution = e;
  p.soil_soil.friction = p.soil_wall.friction = 0.0;
  p.soil_soil.normal_stiffness = p.soil_wall.normal_stiffness = 1e6;
  p.dt_fraction = 1.0 / 50.0;
  return p;
}

// Restitution of one impact; the gap is `phase` of a step plus three steps of free flight.
double measured_restitution(const DemParameters& params, bool on_wall, double phase) {
  ParticleCloud<3> cloud;
  const double m = rho * L * L * L;
  const double m_star = on_wall ? m : 0.5 * m;
  const double h =
      params.dt_fraction * M_PI * std::sqrt(m_star / params.soil_soil.normal_stiffness);
  const double gap = (3.0 + phase) * v0 * h;
  const Vec<3> middle(0.5 * W, 0.4, 0.5 * depth);
  const Vec<3> axis = Vec<3>(1.0, 2.0, -1.5).normalized();
  if (on_wall) {
    cloud.add(ParticleKind::soil, L, rho, Vec<3>(0.5 * W, 0.5 * L + gap, 0.3), Vec<3>(0, -v0, 0));
  } else {
    cloud.add(ParticleKind::soil, L, rho, middle - 0.5 * (L + gap) * axis, 0.5 * v0 * axis);
    cloud.add(ParticleKind::soil, L, rho, middle + 0.5 * (L + gap) * axis, -0.5 * v0 * axis);
  }
  dem::SoilIntegrator<3> soil(cloud, params, W, depth);
  REQUIRE(soil.dt_dem() == Approx(h).epsilon(1e-12));
  test::run_through_one_contact(soil, cloud);
  if (on_wall)
    return cloud.velocity[0].y() / v0;
  const Vec<3> relative = cloud.velocity[1] - cloud.velocity[0];
  CHECK((relative - relative.dot(axis) * axis).norm() < 1e-12 * v0); // head-on stays head-on
  return relative.dot(axis) / v0;
}

double worst_restitution_error(double e, bool on_wall) {
  double worst = 0.0;
  for (int k = 0; k < 10; ++k)
    worst = std::max(worst,
                     std::abs(measured_restitution(frictionless(e), on_wall, 0.1 * k) / e - 1.0));
  return worst;
}

} // namespace

TEST_CASE("3-D: two spheres meeting head-on separate at e times their approach speed",
          "[dem][dem3d][restitution]") {
  for (double e : {0.2, 0.5, 0.8, 1.0}) {
    const double worst = worst_restitution_error(e, false);
    WARN("sphere-sphere, e = " << e << ": worst restitution error " << 100 * worst << " %");
    CHECK(worst < 0.01);
  }
}

TEST_CASE("3-D: a sphere bounces off the floor at e times its impact speed",
          "[dem][dem3d][restitution]") {
  for (double e : {0.2, 0.5, 0.8, 1.0}) {
    const double worst = worst_restitution_error(e, true);
    WARN("sphere-floor, e = " << e << ": worst restitution error " << 100 * worst << " %");
    CHECK(worst < 0.01);
  }
}
