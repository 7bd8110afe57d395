// Free-surface tests, shared over the FreeSurfacePolicy type list: on a rectangular block each
// flags the outer row and no interior particle (a full neighbourhood: from the third row on; the
// second row is reported); with a 5x grain inside the block, which tests misflag the grain's fluid
// neighbours is reported (WARN), not hidden.
#include "operator_fixtures.hpp"

#include "operators/policies.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <vector>

using namespace mpslab;
using namespace mpslab::testing;

namespace {

constexpr double l0 = 0.01;
const NeighbourParams params{2.1, 3.1, l0};

template <class Surface, class R, class S>
std::vector<char> surface_of(const Surface& test, const ParticleCloud<2>& cloud) {
  const Prepared<R, S, 2> lists(cloud, params);
  std::vector<double> n(cloud.size());
  number_density(lists.list, n);
  std::vector<char> surface(cloud.size());
  detect_free_surface(test, cloud, lists.list, lists.ref, n, surface);
  return surface;
}

} // namespace

TEMPLATE_LIST_TEST_CASE("a rectangular block: the outer row is surface, no particle inside is",
                        "[free_surface]", policy_types_t<FreeSurfacePolicy>) {
  constexpr int n = 20;
  const ParticleCloud<2> cloud = square_block<2>(n, l0);
  for (const bool emps : {false, true}) {
    INFO((emps ? "averaged radius, length-ratio weight" : "uniform radius, no weight scaling"));
    const auto surface =
        emps ? surface_of<TestType, AveragedRadius, LengthRatioWeight>(TestType{}, cloud)
             : surface_of<TestType, UniformRadius, NoWeightScaling>(TestType{}, cloud);
    int second_row = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const double d = depth<2>(cloud.position[i], n, l0);
      INFO("particle at (" << cloud.position[i].x() / l0 << ", " << cloud.position[i].y() / l0
                           << ") l0");
      if (d < 1.0)
        CHECK(surface[i] == 1);
      else if (d < 2.0)
        second_row += surface[i];
      else
        CHECK(surface[i] == 0);
    }
    // The second row has a full neighbourhood but for the lattice points at 2 l0 (and, at its four
    // corners, two of them: N = 10 < 0.85 N0 = 10.2 for the neighbour count). Reported, not
    // asserted.
    WARN(TestType::name << (emps ? " (averaged, length_ratio)" : " (uniform, none)") << ": "
                        << second_row << " second-row particles flagged");
  }
}

TEMPLATE_LIST_TEST_CASE("a 5x grain inside the block: misflagged neighbours are reported",
                        "[free_surface]", policy_types_t<FreeSurfacePolicy>) {
  constexpr int n = 30;
  const ParticleCloud<2> cloud = block_with_grain(n, l0, 5.0);
  const std::size_t grain = cloud.size() - 1;
  for (const bool emps : {false, true}) {
    const auto surface =
        emps ? surface_of<TestType, AveragedRadius, LengthRatioWeight>(TestType{}, cloud)
             : surface_of<TestType, UniformRadius, NoWeightScaling>(TestType{}, cloud);
    int misflagged = 0, near = 0;
    for (std::size_t i = 0; i < grain; ++i) {
      const double d = depth<2>(cloud.position[i], n, l0);
      if (d < 1.0)
        CHECK(surface[i] == 1); // the outer row stays surface
      if (d < 4.0)
        continue;
      const double gap = (cloud.position[i] - cloud.position[grain]).norm() / l0;
      near += gap < 3.0 + 2.1 * 3.0; // within the grain's reach R_n = 2.1 (L + l0)/2
      misflagged += surface[i];
    }
    std::ostringstream report;
    report << TestType::name << " ("
           << (emps ? "averaged radius, length_ratio" : "uniform radius, none")
           << "): " << misflagged << " interior fluid particles flagged near the grain (of " << near
           << " within its reach); grain itself " << (surface[grain] ? "flagged" : "not flagged");
    WARN(report.str());
  }
}

TEMPLATE_TEST_CASE("a 3D cube: the outer layer is surface, the inside is not", "[free_surface]",
                   NumberDensitySurface, AreaSurface, AreaScaledSurface, NeighbourCountSurface) {
  constexpr int n = 10;
  const ParticleCloud<3> cloud = square_block<3>(n, l0);
  const Prepared<AveragedRadius, LengthRatioWeight, 3> lists(cloud, params);
  std::vector<double> density(cloud.size());
  number_density(lists.list, density);
  std::vector<char> surface(cloud.size());
  detect_free_surface(TestType{}, cloud, lists.list, lists.ref, density, surface);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double d = depth<3>(cloud.position[i], n, l0);
    if (d < 1.0)
      CHECK(surface[i] == 1);
    if (d > 2.0)
      CHECK(surface[i] == 0);
  }
}

TEST_CASE("the alpha-shape test is 2D only", "[free_surface]") {
  const ParticleCloud<3> cloud = square_block<3>(4, l0);
  const Prepared<UniformRadius, NoWeightScaling, 3> lists(cloud, params);
  std::vector<double> density(cloud.size());
  std::vector<char> surface(cloud.size());
  CHECK_THROWS_AS(
      detect_free_surface(AlphaShapeSurface{}, cloud, lists.list, lists.ref, density, surface),
      std::invalid_argument);
}
