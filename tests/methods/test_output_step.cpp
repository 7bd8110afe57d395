// The step to the next output time (methods/output_step.hpp): no sliver before an output
// time, and plain clipping, bit for bit, where the step divides the interval.
#include "methods/output_step.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

using namespace mpslab;

namespace {

// The steps from 0 to an output time, as the runner takes them with a fixed allowed dt.
std::vector<double> steps_to(double target, double dt) {
  std::vector<double> steps;
  for (double t = 0.0; target - t > 1e-12;) {
    steps.push_back(step_to_output(dt, target - t));
    t += steps.back();
  }
  return steps;
}

} // namespace

TEST_CASE("a Courant step that does not divide the interval leaves no sliver", "[output]") {
  // 0.00025 s to the output at a Courant step of 2.4905e-4 s: plain clipping took 2.4905e-4 and
  // then 9.5e-7 s, the step that broke the dam break up at dt_max 2.5e-4 s.
  const auto two = steps_to(2.5e-4, 2.4905e-4);
  REQUIRE(two.size() == 2);
  CHECK(two[0] == Approx(1.25e-4));
  CHECK(two[1] == Approx(1.25e-4));
  for (const double dt : {1e-4, 0.7e-4, 0.3e-4, 0.26e-4}) {
    const auto steps = steps_to(0.002, dt);
    CHECK(*std::min_element(steps.begin(), steps.end()) >= 0.5 * dt * (1 - 1e-12));
    CHECK(*std::max_element(steps.begin(), steps.end()) <= dt);
  }
}

TEST_CASE("a step that divides the interval is taken unchanged", "[output]") {
  const auto steps = steps_to(0.002, 1.25e-4);
  CHECK(steps.size() == 16);
  for (std::size_t k = 0; k + 1 < steps.size(); ++k)
    CHECK(steps[k] == 1.25e-4); // bit for bit
  CHECK(step_to_output(1.25e-4, 1.25e-4 * (1 + 1e-13)) == 1.25e-4);
  CHECK(step_to_output(1.25e-4, 2.5e-4 * (1 - 1e-13)) == 1.25e-4);
  CHECK(step_to_output(1.25e-4, 0.5e-4) == 0.5e-4);
}
