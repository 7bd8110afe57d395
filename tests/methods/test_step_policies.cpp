// Typed tests over every alternative of each step axis (methods/step_policy_concepts.hpp), as the
// operator axes have: each policy is found by its own name and only by it, and keeps the contract
// the step relies on whatever its formula: a constraint has no source at rest and raises pressure
// under compression, a collision leaves receding pairs alone and conserves the momentum of a
// fluid pair, a PPE density is 1/rho for equal densities and symmetric when it says so, and an
// active shifting moves nothing on a perfect lattice.
#include "methods/step_policy_concepts.hpp"
#include "operators/policy_registry.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

using namespace mpslab;

namespace {

constexpr double l0 = 0.005;

template <class Variant, class P>
void check_registered() {
  const auto chosen = policy_from_name<Variant>(P::name);
  REQUIRE(chosen.has_value());
  CHECK(std::holds_alternative<P>(*chosen));
  CHECK_FALSE(P::description.empty());
  const auto names = policy_names<Variant>();
  CHECK(std::set<std::string_view>(names.begin(), names.end()).size() == names.size());
}

NeighbourList<2> pairs_of(const ParticleCloud<2>& cloud) {
  NeighbourList<2> list;
  build_neighbour_list<UniformRadius, NoWeightScaling>(cloud, NeighbourParams{2.1, 3.1, l0}, list);
  return list;
}

} // namespace

TEMPLATE_LIST_TEST_CASE("constraint: no source at rest, a negative one under compression",
                        "[step_policies]", policy_types_t<ConstraintPolicy>) {
  check_registered<ConstraintPolicy, TestType>();
  const TestType constraint{};
  const double dt = 1e-3, n0 = 6.5;
  CHECK(constraint.source(dt, n0, n0, 0.0) == 0.0);
  // Compressed (n* > n0) and converging (div u* < 0): the PPE source pushes the pressure up.
  CHECK(constraint.source(dt, 1.01 * n0, n0, -0.5) < 0.0);
  CHECK(constraint.diagonal(dt) >= 0.0);
  // uses_divergence says whether the source reads div u*.
  const bool reads_divergence = constraint.source(dt, n0, n0, -0.5) != 0.0;
  CHECK(reads_divergence == TestType::uses_divergence);
}

TEMPLATE_LIST_TEST_CASE("collision: receding pairs untouched, a fluid pair keeps its momentum",
                        "[step_policies]", policy_types_t<CollisionPolicy>) {
  check_registered<CollisionPolicy, TestType>();
  for (const double sign : {1.0, -1.0}) { // approaching, receding
    ParticleCloud<2> cloud;
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.0, 0.0), Vec<2>(sign * 0.8, 0.1));
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.3 * l0, 0.0), Vec<2>(-sign * 0.4, 0.0));
    const Vec<2> momentum = cloud.velocity[0] + cloud.velocity[1];
    const auto before = cloud.velocity;
    TestType{}.apply(cloud, pairs_of(cloud), 1e-4);
    CHECK((cloud.velocity[0] + cloud.velocity[1] - momentum).norm() == Approx(0.0).margin(1e-12));
    if (sign < 0)
      CHECK(cloud.velocity == before);
  }
}

TEMPLATE_LIST_TEST_CASE("PPE density: 1/rho for equal densities, symmetric when declared",
                        "[step_policies]", policy_types_t<PpeDensityPolicy>) {
  check_registered<PpeDensityPolicy, TestType>();
  const std::vector<double> equal{1000.0, 1000.0}, unequal{1000.0, 2650.0};
  CHECK(TestType::factor(equal, 0, 1) == Approx(1e-3));
  const bool symmetric = TestType::factor(unequal, 0, 1) == TestType::factor(unequal, 1, 0);
  CHECK(symmetric == TestType::symmetric);
}

TEMPLATE_LIST_TEST_CASE("shifting: a perfect lattice does not move", "[step_policies]",
                        policy_types_t<ShiftingPolicy>) {
  check_registered<ShiftingPolicy, TestType>();
  if constexpr (TestType::active) {
    ParticleCloud<2> cloud;
    for (int i = -6; i <= 6; ++i)
      for (int j = -6; j <= 6; ++j) {
        const bool outer = std::abs(i) > 4 || std::abs(j) > 4;
        cloud.add(outer ? ParticleKind::wall : ParticleKind::fluid, l0, 1000.0,
                  Vec<2>(i * l0, j * l0));
      }
    const NeighbourParams params{2.1, 3.1, l0};
    const ReferenceValues ref = reference_values<UniformRadius, NoWeightScaling, 2>(cloud, params);
    const std::vector<char> surface(cloud.size(), 0);
    const auto before = cloud.position;
    TestType{}.apply(cloud, pairs_of(cloud), ref, surface, l0);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      CHECK((cloud.position[i] - before[i]).norm() == Approx(0.0).margin(1e-15));
  }
}

TEMPLATE_LIST_TEST_CASE("negative pressure, surface pressure, escape: registered by name",
                        "[step_policies]",
                        decltype(std::tuple_cat(policy_types_t<NegativePressurePolicy>{},
                                                policy_types_t<SurfacePressurePolicy>{},
                                                policy_types_t<EscapePolicy>{}))) {
  if constexpr (NegativePressurePolicyType<TestType>)
    check_registered<NegativePressurePolicy, TestType>();
  else if constexpr (SurfacePressurePolicyType<TestType>)
    check_registered<SurfacePressurePolicy, TestType>();
  else
    check_registered<EscapePolicy, TestType>();
}

TEMPLATE_LIST_TEST_CASE("soil pressure: the head form is a pore-pressure form", "[step_policies]",
                        policy_types_t<SoilPressurePolicy>) {
  check_registered<SoilPressurePolicy, TestType>();
  CHECK((!TestType::head_form || TestType::pore));
}

TEMPLATE_LIST_TEST_CASE("soil boundary: registered by name", "[step_policies]",
                        policy_types_t<SoilBoundaryPolicy>) {
  check_registered<SoilBoundaryPolicy, TestType>();
}

TEMPLATE_LIST_TEST_CASE("wall penetration: only a fluid centre past a wall's first row is moved",
                        "[step_policies]", policy_types_t<WallPenetrationPolicy>) {
  check_registered<WallPenetrationPolicy, TestType>();
  if constexpr (TestType::reflects) {
    // Tank 0.2 x 0.2 m, walls 3 l0 thick; the first row's centre lines at x = -l0/2, 0.2 + l0/2,
    // y = -l0/2.
    ParticleCloud<2> cloud;
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.1, -0.7 * l0), Vec<2>(0.3, -2.0));
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.2 + 0.9 * l0, 0.1), Vec<2>(1.0, 0.0));
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(0.1, 0.1), Vec<2>(0.0, -1.0));  // inside
    cloud.add(ParticleKind::fluid, l0, 1000.0, Vec<2>(-0.05, 0.1), Vec<2>(0.0, 0.0)); // outside
    cloud.add(ParticleKind::wall, l0, 1000.0, Vec<2>(-0.5 * l0, -0.5 * l0));
    const TestType policy{};
    CHECK(policy.apply(cloud, TankBounds{0.2, 0.2, 3 * l0}, l0) == 2);
    CHECK(cloud.position[0].y() == Approx(-0.3 * l0)); // mirrored across y = -l0/2
    CHECK(cloud.velocity[0].x() == 0.3);               // tangential kept
    CHECK(cloud.velocity[0].y() == Approx(2.0 * policy.restitution));
    CHECK(cloud.position[1].x() == Approx(0.2 + 0.1 * l0));
    CHECK(cloud.velocity[1].x() == Approx(-policy.restitution));
    CHECK(cloud.position[2] == Vec<2>(0.1, 0.1));
    CHECK(cloud.position[3] == Vec<2>(-0.05, 0.1)); // beyond the wall: left to the escape rule
    CHECK(cloud.position[4] == Vec<2>(-0.5 * l0, -0.5 * l0)); // walls never move

    // 3-D: the side walls z = 0 and z = depth reflect the same way.
    ParticleCloud<3> box;
    box.add(ParticleKind::fluid, l0, 1000.0, Vec<3>(0.1, 0.1, -0.7 * l0), Vec<3>(0.0, 0.0, -2.0));
    box.add(ParticleKind::fluid, l0, 1000.0, Vec<3>(0.1, 0.1, 0.2 + 0.9 * l0),
            Vec<3>(0.0, 0.0, 1.0));
    box.add(ParticleKind::fluid, l0, 1000.0, Vec<3>(0.1, 0.1, 0.1), Vec<3>(0.0, 0.0, -1.0));
    CHECK(policy.apply(box, TankBounds{0.2, 0.2, 3 * l0, 0.5, 0.2}, l0) == 2);
    CHECK(box.position[0].z() == Approx(-0.3 * l0));
    CHECK(box.velocity[0].z() == Approx(2.0 * policy.restitution));
    CHECK(box.position[1].z() == Approx(0.2 + 0.1 * l0));
    CHECK(box.velocity[1].z() == Approx(-policy.restitution));
    CHECK(box.position[2] == Vec<3>(0.1, 0.1, 0.1));
  }
}
