// The neighbour list's skin (MpsSettings::neighbour_skin) is a cost parameter only: a larger skin
// searches less often and refreshes more pairs, and every skin gives the step the same numbers,
// bit for bit (the pairs within each radius are the same and in the same order; a stored pair
// beyond its radius has zero weights).
#include "methods/mps_step.hpp"
#include "tests/methods/walled_tank.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace mpslab;

namespace {

constexpr double l0 = 0.01;

struct SkinRun {
  ParticleCloud<2> cloud;
  int searches = 0;
};

// 40 steps of 1 ms of the EMPS tank with the water moving sideways at 0.2 m/s (0.02 l0 a step).
SkinRun run_with_skin(double skin) {
  SkinRun run{test::walled_tank_with_soil_particle(l0, 14, 4)};
  for (std::size_t i = 0; i < run.cloud.size(); ++i)
    if (run.cloud.kind[i] == ParticleKind::fluid)
      run.cloud.velocity[i] = Vec<2>(0.2, 0.0);
  MpsSettings settings =
      test::emps_tank_settings(l0, InverseSquareLaplacian{}, "pcg_symmetrised_mic");
  settings.neighbour_skin = skin;
  MpsStep step(settings, run.cloud);
  for (long k = 0; k < 40; ++k)
    run.searches += step.advance(run.cloud, 1e-3, k, k * 1e-3).neighbour_rebuilt ? 1 : 0;
  return run;
}

} // namespace

TEST_CASE("the neighbour skin changes how often the list is searched, not the step's numbers",
          "[mps_step]") {
  const SkinRun none = run_with_skin(0.0);
  const SkinRun usual = run_with_skin(0.4);
  const SkinRun wide = run_with_skin(2.0);
  CHECK(none.searches == 40);
  CHECK(usual.searches < 20);
  CHECK(wide.searches < usual.searches);
  for (const SkinRun* other : {&usual, &wide})
    for (std::size_t i = 0; i < none.cloud.size(); ++i) {
      CHECK(other->cloud.position[i].x() == none.cloud.position[i].x());
      CHECK(other->cloud.position[i].y() == none.cloud.position[i].y());
      CHECK(other->cloud.velocity[i].x() == none.cloud.velocity[i].x());
      CHECK(other->cloud.pressure[i] == none.cloud.pressure[i]);
    }
}
