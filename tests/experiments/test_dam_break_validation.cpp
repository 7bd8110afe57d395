// The Martin & Moyce measures of the dam break (experiments/src/dam_break_validation.hpp): the
// residual column height, the least-squares front speed, the reference-curve reader and the
// summary.json entries they give.
#include "experiments/src/dam_break_validation.hpp"
#include "experiments/src/reference_curve.hpp"
#include "experiments/src/run_record.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mpslab;
namespace fs = std::filesystem;

namespace {

const std::string reference_dir =
    std::string(MPSLAB_SOURCE_DIR) + "/experiments/dam_break/reference/";

std::string error_of(const std::string& text) {
  const fs::path p = fs::path(MPSLAB_BINARY_DIR) / "reference_case.csv";
  std::ofstream(p) << text;
  try {
    read_reference_curve(p.string());
  } catch (const ReferenceFileError& e) {
    return e.what();
  }
  return "";
}

// The piecewise-linear curve through the points, extended along its end segments.
double along(const ReferenceCurve& c, double x) {
  std::size_t k = 1;
  while (k + 1 < c.x.size() && c.x[k] < x)
    ++k;
  return c.y[k - 1] + (c.y[k] - c.y[k - 1]) * (x - c.x[k - 1]) / (c.x[k] - c.x[k - 1]);
}

} // namespace

TEST_CASE("the residual height is the highest fluid at the left wall, plus l0/2", "[dam_break]") {
  const double l0 = 0.01;
  ParticleCloud<2> cloud;
  CHECK(std::isnan(residual_height(cloud, l0)));
  cloud.add(ParticleKind::fluid, l0, 1000, Vec<2>(0.5 * l0, 0.105));
  cloud.add(ParticleKind::fluid, l0, 1000, Vec<2>(1.5 * l0, 0.115));
  cloud.add(ParticleKind::fluid, l0, 1000, Vec<2>(2.5 * l0, 0.300)); // beyond 2 l0 of the wall
  cloud.add(ParticleKind::wall, l0, 1000, Vec<2>(-0.5 * l0, 0.400)); // a wall, not fluid
  CHECK(residual_height(cloud, l0) == Approx(0.12));
}

TEST_CASE("the least-squares slope fits a line over its window only", "[dam_break]") {
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0, 4.0}, y{9.0, 1.5, 2.0, 2.5, -7.0};
  CHECK(least_squares_slope(x, y, 1.0, 3.0) == Approx(0.5));
  CHECK(std::isnan(least_squares_slope(x, y, 1.5, 1.9)));
}

TEST_CASE("the committed Martin & Moyce references read, with their ranges", "[dam_break]") {
  const ReferenceCurve front =
      read_reference_curve(reference_dir + "martin_moyce_1952_n2_front.csv");
  CHECK(front.x.size() == 15);
  CHECK(front.x.back() == 3.33);
  const ReferenceCurve residual =
      read_reference_curve(reference_dir + "martin_moyce_1952_n2_residual.csv");
  CHECK(residual.x.size() == 11);
  CHECK(residual.x.front() == 0.56);
  CHECK(residual.y.back() == 0.39);
}

TEST_CASE("a bad reference curve names the file, the line and what was expected", "[dam_break]") {
  CHECK_THAT(error_of("tau,H\n0.5,1\n0.6\n"), Catch::Contains("reference_case.csv:3: expected two "
                                                              "finite numbers 'x,y', got '0.6'"));
  CHECK_THAT(error_of("# c\n0.5,1\n0.6,2\n"), Catch::Contains(":2: expected a header"));
  CHECK_THAT(error_of("tau,H\n0.5,1\n0.5,2\n"), Catch::Contains(":3: expected x increasing"));
  CHECK_THAT(error_of("tau,H\n0.5,inf\n0.6,2\n"), Catch::Contains(":2: expected two finite"));
  CHECK_THAT(error_of("tau,H\n0.5,1\n"), Catch::Contains("expected at least two data rows, got 1"));
  CHECK_THAT(error_of(""), Catch::Contains("expected a header and data rows, got none"));
  CHECK(error_of("\xEF\xBB\xBFtau,H\r\n0.5,1\r\n0.6,2\r\n").empty());
}

TEST_CASE("a run that follows the references exactly has no error", "[dam_break]") {
  // Rows made from the references themselves (a = 0.1 m, n^2 = 2): the front and the residual
  // column interpolate the data, so every error is round-off.
  RunConfig c;
  c.geometry.column_width = 0.1;
  c.geometry.column_height = 0.2;
  c.output.front_reference = reference_dir + "martin_moyce_1952_n2_front.csv";
  c.output.residual_reference = reference_dir + "martin_moyce_1952_n2_residual.csv";
  const ReferenceCurve front = read_reference_curve(c.output.front_reference);
  const ReferenceCurve residual = read_reference_curve(c.output.residual_reference);
  const double a = 0.1, g = c.gravity;
  std::vector<std::vector<double>> rows;
  for (double t = 0.0; t <= 0.3 + 1e-12; t += 0.001) {
    std::vector<double> row(series::first_probe, NAN);
    row[series::t] = t;
    const double T = t * std::sqrt(2 * g / a), tau = t * std::sqrt(g / a);
    row[series::front_x] = a * along(front, T);
    row[series::residual_height] = 0.2 * along(residual, tau);
    rows.push_back(row);
  }
  nlohmann::json v;
  martin_moyce_validation(c, rows, v);
  INFO(v.dump());
  CHECK(v["martin_moyce_rms_rel_error"].get<double>() < 0.01);
  CHECK(v["martin_moyce_residual_points"] == 11);
  CHECK(v["martin_moyce_residual_rms_rel_error"].get<double>() < 0.01);
  // The run's front is the data's piecewise-linear curve, sampled at 1 ms: the same slope within
  // a per cent; the data's own slope over 1.8 <= T <= 3.3 is about 1.4.
  CHECK(std::abs(v["martin_moyce_front_speed_rel_error"].get<double>()) < 0.01);
  CHECK(v["martin_moyce_front_speed_reference"].get<double>() == Approx(1.4).epsilon(0.1));
  // A run that ends before T = 3.3 has no front speed; its residual error covers what it reaches.
  rows.resize(150); // t <= 0.149 s: T < 2.1, tau < 1.48
  martin_moyce_validation(c, rows, v);
  CHECK(v["martin_moyce_front_speed_rel_error"].is_null());
  CHECK(v["martin_moyce_residual_points"] == 6); // tau = 0.56 ... 1.46
}
