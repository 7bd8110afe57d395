// Policy parameters declared in the policies (operators/policy_parameter.hpp): each default lies in
// its own range, a key shared by two free-surface tests is declared alike in both, and setting a
// parameter by key is range-checked and reaches only the policy that declares it.
#include "operators/policies.hpp"
#include "operators/policy_parameter.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <string>

using namespace mpslab;

TEMPLATE_LIST_TEST_CASE("free-surface parameters: defaults within their declared ranges",
                        "[policies][parameters]", policy_types_t<FreeSurfacePolicy>) {
  for_each_parameter<TestType>([](const PolicyParameter<TestType>& p) {
    INFO(TestType::name << "." << p.key);
    CHECK(p.admits(p.default_value()));
    CHECK_FALSE(p.doc.empty());
    CHECK_FALSE(p.admits(p.max * 2 + 1));
  });
}

TEST_CASE("a key shared by free-surface tests is declared alike", "[policies][parameters]") {
  std::map<std::string, std::string> seen; // key -> "default range doc"
  for_each_variant_parameter<FreeSurfacePolicy>([&](std::string_view, const auto& p) {
    const std::string declared =
        std::to_string(p.default_value()) + " " + admissible_range(p) + " " + std::string(p.doc);
    const auto [it, inserted] = seen.emplace(std::string(p.key), declared);
    INFO(p.key);
    CHECK(it->second == declared);
  });
  CHECK(seen.count("area_c") == 1);
}

TEST_CASE("setting a parameter by key is range-checked and reaches only its policy",
          "[policies][parameters]") {
  FreeSurfacePolicy surface = AreaCoveredSurface{};
  CHECK(set_policy_parameter(surface, "area_c", 0.9));
  CHECK(std::get<AreaCoveredSurface>(surface).c == 0.9);
  CHECK_FALSE(set_policy_parameter(surface, "beta", 0.9)); // not area_covered's
  CHECK_THROWS_WITH(set_policy_parameter(surface, "area_c", 1.5),
                    Catch::Contains("policies.area_c") && Catch::Contains("> 0 and <= 1"));
  CHECK(std::get<AreaCoveredSurface>(surface).c == 0.9);
  CHECK(free_surface_policies_with("area_c") == "area, area_scaled, area_covered");
  CHECK(free_surface_policies_with("gamma").empty());
}
