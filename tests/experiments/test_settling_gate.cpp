// The dry settling of a dam break's pile: the gate that holds the water column stands at its face
// while the pile settles, and a pile that still reaches into the water stops the run at the release
// (experiments/src/soil_coupling.hpp).
#include "experiments/src/config.hpp"
#include "experiments/src/scenario.hpp"
#include "experiments/src/soil_coupling.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;

namespace {

RunConfig seed_pile(double centre_x) {
  RunConfig c;
  c.geometry = {0.6, 0.4, 0.2, 0.3};
  c.particles.l0 = 0.005;
  c.soil.model = "grains";
  c.soil.centre_x = centre_x;
  return c;
}

std::size_t first_of(const ParticleCloud<2>& cloud, ParticleKind kind) {
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == kind)
      return i;
  return cloud.size();
}

} // namespace

TEST_CASE("the settling gate stands at the water column's face when the pile is right of it",
          "[scenario]") {
  const RunConfig beside = seed_pile(0.40);
  CHECK(settling_gate(beside, build_scenario(beside)) == Approx(0.2));
  // The pile of 9 grains of 2.5 cm centred at 0.30 m starts at 0.1875 m, inside the column's span.
  const RunConfig astride = seed_pile(0.30);
  CHECK(settling_gate(astride, build_scenario(astride)) == 0.0);
}

TEST_CASE("a soil particle inside a fluid particle after the settling is an error that names both",
          "[scenario]") {
  const RunConfig config = seed_pile(0.40);
  ParticleCloud<2> cloud = build_scenario(config);
  CHECK_NOTHROW(check_clear_of_water(cloud));
  const std::size_t grain = first_of(cloud, ParticleKind::soil);
  const std::size_t water = first_of(cloud, ParticleKind::fluid);
  cloud.position[grain] =
      cloud.position[water] + Vec<2>(0.01, 0.0); // 1 cm: inside (contact 1.5 cm)
  CHECK_THROWS_WITH(check_clear_of_water(cloud),
                    Catch::Contains("soil.settle_time") &&
                        Catch::Contains("soil particle " + std::to_string(grain)) &&
                        Catch::Contains("fluid particle " + std::to_string(water)));
}
