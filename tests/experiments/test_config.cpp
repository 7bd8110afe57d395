// Config parsing: every kind of bad input is an error naming the file, line and key, and what was
// expected.
#include "experiments/src/config.hpp"
#include "experiments/src/step_settings.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <string>

using namespace mpslab;

namespace {

const std::string minimal = R"(
[geometry]
tank_width = 0.6
tank_height = 0.4
column_width = 0.2
column_height = 0.3

[particles]
l0 = 0.01

[time]
end = 0.1
)";

template <class P>
struct in_parameter_tuple : std::bool_constant<!ParameterisedPolicy<P> || configured_policy<P>> {};

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(text, "case.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("a minimal config parses with defaults", "[config]") {
  const RunConfig c = parse_config(minimal, "case.toml");
  CHECK(c.name == "case");
  CHECK(c.particles.l0 == 0.01);
  CHECK(c.policies.radius == "uniform");
  CHECK(c.policies.re_lap == 3.1);
  CHECK(c.solver.tolerance == 1e-8);
}

TEST_CASE("an unknown key names file, line and key, and lists the valid ones", "[config]") {
  const std::string e = error_of(minimal + "[fluid]\ndensityy = 1000\n");
  CHECK_THAT(e, Catch::Contains("case.toml:14"));
  CHECK_THAT(e, Catch::Contains("fluid.densityy"));
  CHECK_THAT(e, Catch::Contains("unknown key"));
  CHECK_THAT(e, Catch::Contains("viscosity"));
  CHECK_THAT(error_of(minimal + "[fluids]\ndensity = 1\n"), Catch::Contains("unknown section"));
}

TEST_CASE("a wrong type is an error", "[config]") {
  const std::string e = error_of(minimal + "[fluid]\ndensity = \"heavy\"\n");
  CHECK_THAT(e, Catch::Contains("case.toml:14"));
  CHECK_THAT(e, Catch::Contains("fluid.density"));
  CHECK_THAT(e, Catch::Contains("expected a number"));
  CHECK_THAT(error_of(minimal, {"time.max_steps=1.5"}), Catch::Contains("expected an integer"));
  CHECK_THAT(error_of(minimal + "[output]\nprogress = 1\n"),
             Catch::Contains("expected true or false"));
}

TEST_CASE("a missing required key is an error", "[config]") {
  std::string text = minimal;
  text.replace(text.find("l0 = 0.01"), 9, "");
  CHECK_THAT(error_of(text), Catch::Contains("missing required key 'particles.l0'"));
}

TEST_CASE("out-of-range values are errors", "[config]") {
  CHECK_THAT(error_of(minimal, {"particles.l0=-0.01"}), Catch::Contains("--set particles.l0"));
  CHECK_THAT(error_of(minimal, {"particles.l0=-0.01"}),
             Catch::Contains("expected a finite number > 0"));
  const std::string column = error_of(minimal, {"geometry.column_width=0.8"});
  CHECK_THAT(column, Catch::Contains("geometry.column_width"));
  CHECK_THAT(column, Catch::Contains("no wider than the tank"));
  CHECK_THAT(error_of(minimal + "[solver]\ntolerance = nan\n"), Catch::Contains("finite"));
  CHECK_THAT(error_of(minimal + "[soil]\nmodel = \"grains\"\ncentre_x = 0.59\n"),
             Catch::Contains("soil.centre_x"));
}

TEST_CASE("an unknown policy name lists the valid names", "[config]") {
  const std::string e = error_of(minimal + "[policies]\nradius = \"avg\"\n");
  CHECK_THAT(e, Catch::Contains("policies.radius"));
  CHECK_THAT(e, Catch::Contains("uniform"));
  CHECK_THAT(e, Catch::Contains("averaged"));
  CHECK_THAT(error_of(minimal, {"solver.name=nosuch"}), Catch::Contains("eigen_cg_ic"));
}

TEST_CASE("a solver that cannot solve the policies' PPE is refused when the config is read",
          "[config]") {
  // CG needs a symmetric matrix; a size-weighted kernel makes the PPE general.
  const std::string e = error_of(minimal, {"policies.weight=length_ratio"});
  CHECK_THAT(e, Catch::Contains("solver.name"));
  CHECK_THAT(e, Catch::Contains("needs a symmetric PPE matrix"));
  CHECK_THAT(error_of(minimal, {"policies.laplacian=inverse_square", "solver.name=cholmod"}),
             Catch::Contains("needs a symmetric PPE matrix"));
  CHECK_NOTHROW(parse_config(minimal, "case.toml",
                             {"policies.weight=length_ratio", "solver.name=eigen_bicgstab_ilut"}));
}

TEST_CASE("a syntax error names the line", "[config]") {
  CHECK_THAT(error_of(minimal + "[fluid\n"), Catch::Contains("case.toml:13"));
  CHECK_THAT(error_of(minimal + "[fluid\n"), Catch::Contains("syntax"));
}

TEST_CASE("command-line overrides set any key, bare words are strings", "[config]") {
  const RunConfig c = parse_config(minimal, "case.toml",
                                   {"policies.radius=averaged", "solver.name=eigen_bicgstab_ilut",
                                    "time.end=0.5", "output.snapshot_times=[0.1, 0.57]"});
  CHECK(c.policies.radius == "averaged");
  CHECK(c.time.end == 0.5);
  CHECK(c.output.snapshot_times == std::vector<double>{0.1, 0.57});
  CHECK_THAT(error_of(minimal, {"policies.radius"}), Catch::Contains("section.key=value"));
}

TEST_CASE("resolved.toml reproduces the effective config", "[config]") {
  RunConfig c =
      parse_config(minimal + "[[probes]]\nname = \"floor\"\nx = 0.1\ny = 0.01\n", "case.toml",
                   {"policies.weight=length_ratio", "solver.name=eigen_bicgstab_ilut"});
  const RunConfig again = parse_config(to_toml(c), "case.toml");
  CHECK(to_toml(again) == to_toml(c));
  CHECK(again.policies.weight == "length_ratio");
  REQUIRE(again.probes.size() == 1);
  CHECK(again.probes[0].name == "floor");
}

TEST_CASE("solver.method and solver.preconditioner choose a solver as solver.name does",
          "[config]") {
  const RunConfig by_pair = parse_config(
      minimal + "[solver]\nmethod = \"cg\"\npreconditioner = \"block_mic\"\n", "case.toml");
  CHECK(by_pair.solver.name == "pcg_block_mic");
  const RunConfig by_name = parse_config(minimal + "[solver]\nname = \"umfpack\"\n", "case.toml");
  CHECK(by_name.solver.method == "direct");
  CHECK(by_name.solver.preconditioner == "lu");
  // The defaults agree with each other.
  const RunConfig defaults = parse_config(minimal, "case.toml");
  CHECK(defaults.solver.name == "eigen_cg_ic");
  CHECK(defaults.solver.method == "cg");
  CHECK(defaults.solver.preconditioner == "ic");
  // Both ways at one level must agree; an override of either replaces the file's choice.
  const std::string both = minimal + "[solver]\nname = \"cholmod\"\nmethod = \"cg\"\n"
                                     "preconditioner = \"jacobi\"\n";
  CHECK_THAT(error_of(both), Catch::Contains("solver.name") && Catch::Contains("eigen_cg_jacobi"));
  CHECK(parse_config(both, "case.toml", {"solver.name=cholmod"}).solver.method == "direct");
  CHECK(parse_config(both, "case.toml", {"solver.method=bicgstab", "solver.preconditioner=ilut"})
            .solver.name == "eigen_bicgstab_ilut");
  // A preconditioner the method does not have lists the ones it has.
  const std::string e = error_of(minimal, {"solver.method=bicgstab"});
  CHECK_THAT(e, Catch::Contains("solver.") && Catch::Contains("jacobi, ilut"));
  CHECK_THAT(error_of(minimal, {"solver.method=gmres"}),
             Catch::Contains("solver.method") && Catch::Contains("cg, bicgstab, direct"));
  // resolved.toml keeps all three, and reads back to the same choice.
  const RunConfig again = parse_config(to_toml(by_pair), "case.toml");
  CHECK(again.solver.name == "pcg_block_mic");
  CHECK(to_toml(again) == to_toml(by_pair));
}

TEST_CASE("policy parameters: one declaration each, read from [policies] into the chosen policy",
          "[config]") {
  // Every parameter key of the tuple is a [policies] key, and a shared key is declared alike.
  std::map<std::string, std::string> declared;
  std::apply(
      [&](const auto&... policy) {
        (for_each_parameter<std::remove_cvref_t<decltype(policy)>>([&](const auto& p) {
           const std::string d = std::to_string(p.default_value()) + admissible_range(p);
           const auto [it, inserted] = declared.emplace(std::string(p.key), d);
           INFO(p.key);
           CHECK(it->second == d);
         }),
         ...);
      },
      ParameterisedPolicies{});
  CHECK(declared.size() == 15);
  // Every policy of every axis that declares parameters is in the tuple (else its keys would not
  // be read).
  auto all_in_tuple = []<class... V>(std::type_identity<V>...) {
    return (every_alternative_fits<V, in_parameter_tuple> && ...);
  };
  CHECK(all_in_tuple(
      std::type_identity<RadiusPolicy>{}, std::type_identity<WeightPolicy>{},
      std::type_identity<GradientPolicy>{}, std::type_identity<DivergencePolicy>{},
      std::type_identity<LaplacianPolicy>{}, std::type_identity<FreeSurfacePolicy>{},
      std::type_identity<ConstraintPolicy>{}, std::type_identity<CollisionPolicy>{},
      std::type_identity<PpeDensityPolicy>{}, std::type_identity<NegativePressurePolicy>{},
      std::type_identity<SurfacePressurePolicy>{}, std::type_identity<EscapePolicy>{},
      std::type_identity<SoilPressurePolicy>{}, std::type_identity<SoilBoundaryPolicy>{},
      std::type_identity<ShiftingPolicy>{}, std::type_identity<WallPenetrationPolicy>{}));
  const RunConfig c = parse_config(minimal, "case.toml",
                                   {"policies.constraint=mixed", "policies.mixed_gamma=0.05",
                                    "policies.free_surface=area_scaled", "policies.area_c=0.9",
                                    "policies.collision_wall_ratio=0.8",
                                    "policies.shifting=fickian", "policies.shifting_max=0.2"});
  const MpsSettings s = mps_settings(c, 0.0);
  CHECK(std::get<MixedConstraint>(s.constraint).gamma == 0.05);
  CHECK(std::get<MixedConstraint>(s.constraint).alpha == MixedConstraint{}.alpha);
  CHECK(std::get<AreaScaledSurface>(s.operators.free_surface).c == 0.9);
  CHECK(std::get<TextbookCollision>(s.collision).alpha_c_wall == 0.8);
  CHECK(std::get<FickianShifting>(s.shifting).max_shift == 0.2);
  // The declared range is the config's check.
  CHECK_THAT(error_of(minimal, {"policies.area_c=1.5"}),
             Catch::Contains("policies.area_c") && Catch::Contains("<= 1"));
  // resolved.toml writes a shared key once, with the value read.
  const std::string resolved = to_toml(c);
  CHECK(resolved.find("area_c = 0.9") != std::string::npos);
  CHECK(resolved.find("area_c", resolved.find("area_c") + 1) == std::string::npos);
}
