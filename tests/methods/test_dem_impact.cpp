// Normal impact (docs/method.md section 4): a 2.5 cm grain on another or on the floor returns the
// configured restitution. The contact can start anywhere within a step, so each e is run for 10
// onset phases spread over one step and the worst case is asserted: within 1 % at dt_dem = t_c/50.
// The error at the default t_c/20 is reported, not asserted. Also: the maximum overlap is reported,
// bounded by the undamped v0 sqrt(m*/k), and an overlap beyond max_overlap_fraction stops the run
// with a message naming the particle and the wall.
#include "methods/soil_integrator.hpp"
#include "tests/methods/dem_contact_run.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, v0 = 1.0, W = 1.0;

DemParameters frictionless(double e, double dt_fraction, bool onset_correction = true) {
  DemParameters p;
  p.soil_soil.restitution = p.soil_wall.restitution = e;
  p.soil_soil.friction = p.soil_wall.friction = 0.0;
  p.dt_fraction = dt_fraction;
  p.onset_damping_correction = onset_correction;
  return p;
}

// Restitution of one impact; the gap is `phase` of a step plus three steps of free flight.
double measured_restitution(const DemParameters& params, bool on_wall, double phase) {
  ParticleCloud<2> cloud;
  const double m = rho * L * L;
  const double m_star = on_wall ? m : 0.5 * m;
  const double h =
      params.dt_fraction * M_PI * std::sqrt(m_star / params.soil_soil.normal_stiffness);
  const double gap = (3.0 + phase) * v0 * h;
  if (on_wall) {
    cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.5 * W, 0.5 * L + gap), Vec<2>(0.0, -v0));
  } else {
    cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.5 * W - 0.5 * (L + gap), 0.5),
              Vec<2>(0.5 * v0, 0));
    cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.5 * W + 0.5 * (L + gap), 0.5),
              Vec<2>(-0.5 * v0, 0));
  }
  SoilIntegrator soil(cloud, params, W);
  REQUIRE(soil.dt_dem() == Approx(h).epsilon(1e-12));
  test::run_through_one_contact(soil, cloud);
  if (on_wall)
    return cloud.velocity[0].y() / v0;
  return (cloud.velocity[1].x() - cloud.velocity[0].x()) / v0;
}

struct PhaseErrors {
  double worst = 0.0, mean = 0.0;
};

PhaseErrors restitution_errors(double e, double dt_fraction, bool on_wall, bool onset = true) {
  PhaseErrors errors;
  const int phases = 10;
  for (int k = 0; k < phases; ++k) {
    const double error =
        measured_restitution(frictionless(e, dt_fraction, onset), on_wall, (k + 0.5) / phases) / e -
        1.0;
    errors.worst = std::max(errors.worst, std::abs(error));
    errors.mean += error / phases;
  }
  return errors;
}

} // namespace

TEST_CASE("normal impact returns the configured restitution", "[dem][impact]") {
  std::ostringstream table;
  table << "restitution error (worst over 10 onset phases / mean), pair | wall\n";
  table << "  e    t_c/50 pair      t_c/50 wall      t_c/20 pair      t_c/20 wall\n";
  for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    INFO("e = " << e);
    const PhaseErrors pair50 = restitution_errors(e, 1.0 / 50.0, false);
    const PhaseErrors wall50 = restitution_errors(e, 1.0 / 50.0, true);
    CHECK(pair50.worst < 0.01);
    CHECK(wall50.worst < 0.01);
    const PhaseErrors pair20 = restitution_errors(e, 1.0 / 20.0, false);
    const PhaseErrors wall20 = restitution_errors(e, 1.0 / 20.0, true);
    char line[160];
    std::snprintf(line, sizeof line,
                  "  %.1f  %6.3f%% %6.3f%%  %6.3f%% %6.3f%%  %6.3f%% %6.3f%%  %6.3f%% %6.3f%%\n", e,
                  100 * pair50.worst, 100 * pair50.mean, 100 * wall50.worst, 100 * wall50.mean,
                  100 * pair20.worst, 100 * pair20.mean, 100 * wall20.worst, 100 * wall20.mean);
    table << line;
  }
  WARN(table.str());
}

TEST_CASE("without the onset correction the damping jump costs several per cent", "[dem][impact]") {
  // Not a requirement: documents why onset_damping_correction is on by default.
  const PhaseErrors plain = restitution_errors(0.2, 1.0 / 50.0, true, false);
  const PhaseErrors corrected = restitution_errors(0.2, 1.0 / 50.0, true, true);
  WARN("e = 0.2, t_c/50, wall: worst error " << 100 * plain.worst << " % without onset correction, "
                                             << 100 * corrected.worst << " % with");
  CHECK(corrected.worst < plain.worst);
}

TEST_CASE("maximum overlap is reported and bounded", "[dem][impact]") {
  ParticleCloud<2> cloud;
  cloud.add(ParticleKind::soil, L, rho, Vec<2>(0.5 * W, 0.5 * L + 1e-4), Vec<2>(0.0, -v0));
  DemParameters params;
  SoilIntegrator soil(cloud, params, W);
  const std::vector<Vec<2>> no_force(1, Vec<2>::Zero());
  for (int step = 0; step < 100; ++step)
    soil.advance(cloud, no_force, 1e-4);
  const double undamped = v0 * std::sqrt(rho * L * L / params.soil_wall.normal_stiffness);
  WARN("1 m/s on the floor, 2.5 cm grain, e = 0.5: max overlap "
       << soil.max_overlap() * 1e6 << " um = " << 100 * soil.max_relative_overlap()
       << " % of L (undamped bound " << 100 * undamped / L << " %)");
  CHECK(soil.max_overlap() > 0.5 * undamped);
  CHECK(soil.max_overlap() <= undamped);
  CHECK(soil.max_relative_overlap() == Approx(soil.max_overlap() / L));
  soil.reset_max_overlap();
  CHECK(soil.max_overlap() == 0.0);

  ParticleCloud<2> fast;
  fast.add(ParticleKind::soil, L, rho, Vec<2>(0.5 * W, 0.5 * L + 1e-4), Vec<2>(0.0, -v0));
  fast.add(ParticleKind::fluid, 0.005, 1000.0, Vec<2>(0.1, 0.1));
  params.max_overlap_fraction = 0.001; // the impact reaches 0.36 %
  SoilIntegrator strict(fast, params, W);
  const std::vector<Vec<2>> none(2, Vec<2>::Zero());
  try {
    for (int step = 0; step < 100; ++step)
      strict.advance(fast, none, 1e-4);
    FAIL("no error for an overlap beyond the bound");
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.find("soil particle 0") != std::string::npos);
    CHECK(message.find("floor") != std::string::npos);
    CHECK(message.find("t = ") != std::string::npos);
  }
}
