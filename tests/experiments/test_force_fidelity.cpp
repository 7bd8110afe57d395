// Short versions of experiments/force_fidelity/: held bodies in still water feel their buoyancy,
// a held pile of groups feels it under pore_head, and water seeps through a porous weir of held
// grains and not through a closed one.
#include "run_fixture.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

using namespace mpslab;
using namespace mpslab::test_runs;

namespace {

// The last time-series row's front_x: how far along the floor the water has come.
double last_front_x(const std::string& name) {
  std::istringstream rows(
      slurp(std::string(MPSLAB_BINARY_DIR) + "/test_runs/" + name + "/timeseries.csv"));
  std::string line, last;
  while (std::getline(rows, line))
    if (!line.empty())
      last = line;
  std::istringstream cells(last);
  std::string t, dt, front;
  std::getline(cells, t, ',');
  std::getline(cells, dt, ',');
  std::getline(cells, front, ',');
  return std::stod(front);
}

} // namespace

TEST_CASE("held soil bodies in still water feel their buoyancy", "[run][regression][force]") {
  // experiments/force_fidelity/buoyancy.toml, short: 0.8 s, the force averaged over the last half.
  // The full runs (3 s, reports/force_fidelity/buoyancy.md) hold the ratio to a few per cent; in
  // 0.4 s the per-step noise of the pressure leaves about 10 %. A group whose member-member
  // gradient pairs were dropped would get 4-10 % of its buoyancy (internal_pairs.py).
  const std::vector<std::string> group{"soil.model=groups", "soil.density=3500"};
  for (const auto& [name, overrides] :
       {std::pair<std::string, std::vector<std::string>>{"grain", {}}, {"group", group}}) {
    const auto s = run("buoyancy_" + name, std::vector<std::string>{"time.end=0.8"} + overrides,
                       "force_fidelity/buoyancy");
    const auto& v = s["validation"];
    WARN(name << " at mid-depth in EMPS water: force / (rho g V) " << v["soil_vertical_force_ratio"]
              << " +- " << v["soil_vertical_force_ratio_stderr"]);
    CHECK(s["soil"]["fixed"] == true);
    CHECK(s["soil"]["centroid_travel_m"].get<double>() == 0.0);
    CHECK(v["soil_vertical_force_ratio"].get<double>() == Approx(1.0).margin(0.2));
  }
}

TEST_CASE("a held pile of rigid groups in EMPS water feels its buoyancy under pore_head",
          "[run][regression][force]") {
  // The pile of reports/force_fidelity/buoyancy.md, short: 9 groups (rows 4-3-2) resting on the
  // floor, 0.8 s. Under pore_pressure the water pushes this pile down (about -2.5 times its
  // buoyancy): members and pore water inside the pile are taken for free surface and the floor
  // under it has no hydrostatic condition (soil_pressure.hpp). Under pore_head it feels 0.91 of it;
  // without the piezometric head of the floor and soil rows 0.79, with pore water that can be free
  // surface -0.89.
  const auto s = run("pile_pore_head",
                     {"time.end=0.8", "policies.soil_pressure=pore_head", "soil.model=groups",
                      "soil.density=3500", "soil.rows=[4,3,2]", "soil.base_y=0",
                      "geometry.tank_width=0.3", "geometry.column_width=0.3", "soil.centre_x=0.15"},
                     "force_fidelity/buoyancy");
  const auto& v = s["validation"];
  WARN("pile of 9 groups, pore_head: force / (rho g V) " << v["soil_vertical_force_ratio"] << " +- "
                                                         << v["soil_vertical_force_ratio_stderr"]);
  CHECK(s["soil"]["fixed"] == true);
  CHECK(s["soil"]["displaced_volume_m2"].get<double>() == Approx(9 * 19 * 0.005 * 0.005));
  CHECK(v["soil_vertical_force_ratio"].get<double>() == Approx(1.0).margin(0.15));
}

TEST_CASE("water seeps through a porous weir of held grains, not through a closed one",
          "[run][regression][force]") {
  // experiments/force_fidelity/seepage.toml, short: 0.5 s. With 0.4 diameters between grains the
  // weir spans x = 0.208-0.332 m and the water is past it, along the floor to near the far wall
  // (0.587 m measured). Touching grains (2-D: every pore closed) span 0.220-0.320 m and the water
  // stays in their outer notches (0.246 m measured).
  run("seepage_open", {"time.end=0.5", "output.snapshot_times=[0.0]"}, "force_fidelity/seepage");
  const double open = last_front_x("seepage_open");
  run("seepage_closed", {"time.end=0.5", "output.snapshot_times=[0.0]", "soil.gap=0"},
      "force_fidelity/seepage");
  const double closed = last_front_x("seepage_closed");
  WARN("front at 0.5 s: open weir " << open << " m, closed weir " << closed << " m");
  CHECK(open > 0.45);
  CHECK(closed < 0.30);
}
