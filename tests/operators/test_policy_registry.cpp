// The run-time registry of the operator policies: names, lookup, the error listing valid names,
// config keys.
#include "operators/policies.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace mpslab;

namespace {

template <class Variant>
void check_axis() {
  const auto names = policy_names<Variant>();
  REQUIRE(names.size() == std::variant_size_v<Variant>);
  CHECK(std::set<std::string_view>(names.begin(), names.end()).size() == names.size()); // unique
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto chosen = policy_from_name<Variant>(names[k]);
    REQUIRE(chosen.has_value());
    CHECK(chosen->index() == k);
    CHECK(policy_name(*chosen) == names[k]);
  }
  CHECK_FALSE(policy_from_name<Variant>("no_such_policy").has_value());
  for (const auto& info : policy_list<Variant>())
    CHECK_FALSE(info.description.empty());
}

} // namespace

TEST_CASE("every axis lists unique names that round-trip", "[policies]") {
  check_axis<RadiusPolicy>();
  check_axis<WeightPolicy>();
  check_axis<GradientPolicy>();
  check_axis<DivergencePolicy>();
  check_axis<LaplacianPolicy>();
  check_axis<FreeSurfacePolicy>();
  CHECK(policy_names_joined<RadiusPolicy>() == "uniform, averaged");
  CHECK(policy_names_joined<FreeSurfacePolicy>() ==
        "number_density, area, area_scaled, area_covered, neighbour_count, alpha_shape");
  CHECK(operator_policy_axes().size() == 6);
}

TEST_CASE("an unknown name is an error listing the valid ones", "[policies]") {
  try {
    policy_from_name_or_throw<GradientPolicy>("gradient", "lsmps");
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()) ==
          "unknown gradient policy 'lsmps'; valid: classic, directional, cmps, corrected, "
          "corrected_minimum");
  }
}

TEST_CASE("config keys set policies and their typed parameters", "[policies]") {
  OperatorPolicies p;
  set_operator_policy(p, "radius", "averaged");
  set_operator_policy(p, "weight", "length_ratio");
  set_operator_policy(p, "gradient", "directional");
  set_operator_policy(p, "divergence", "directional");
  set_operator_policy(p, "laplacian", "instantaneous");
  set_operator_policy(p, "re_n", "2.5");
  set_operator_policy(p, "re_lap", "4");
  set_operator_policy(p, "beta", "0.95");
  CHECK(std::holds_alternative<AveragedRadius>(p.radius));
  CHECK(std::holds_alternative<LengthRatioWeight>(p.weight));
  CHECK(std::holds_alternative<DirectionalGradient>(p.gradient));
  CHECK(std::holds_alternative<DirectionalDivergence>(p.divergence));
  CHECK(std::holds_alternative<InstantaneousLaplacian>(p.laplacian));
  CHECK(p.neighbours.re_n == 2.5);
  CHECK(p.neighbours.re_lap == 4.0);
  CHECK(std::get<NumberDensitySurface>(p.free_surface).beta == 0.95);
  // A threshold of a test that is not chosen would be silently unused: an error.
  CHECK_THROWS_AS(set_operator_policy(p, "area_c", "0.9"), std::invalid_argument);
  set_operator_policy(p, "free_surface", "area_scaled");
  set_operator_policy(p, "area_c", "0.9");
  CHECK(std::get<AreaScaledSurface>(p.free_surface).c == 0.9);
  CHECK_THROWS_AS(set_operator_policy(p, "re_n", "-1"), std::invalid_argument);
  CHECK_THROWS_AS(set_operator_policy(p, "re_n", "2.1x"), std::invalid_argument);
  CHECK_THROWS_AS(set_operator_policy(p, "radius", "huge"), std::invalid_argument);
  CHECK_THROWS_AS(set_operator_policy(p, "colour", "red"), std::invalid_argument);
}
