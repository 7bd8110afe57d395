// Whole runs: a valid run folder (VTK XML, CSV, summary), and short regression versions of the
// water experiments (coarse dam break against Martin & Moyce, coarse hydrostatic tank) for classic
// and EMPS policies.
#include "run_fixture.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace mpslab;
using namespace mpslab::test_runs;
namespace fs = std::filesystem;

namespace {

// dt_max 1e-3 s is stable at l0 = a/10 (the a/40 experiment runs at 1.25e-4,
// experiments/dam_break/).
const std::vector<std::string> coarse_dam_break{"particles.l0=0.01", "time.end=0.26",
                                                "time.dt_max=1e-3", "output.snapshot_times=[0.0]"};
const std::vector<std::string> emps{
    "policies.radius=averaged",         "policies.weight=length_ratio",
    "policies.gradient=directional",    "policies.divergence=directional",
    "policies.laplacian=instantaneous", "policies.free_surface=area",
    "policies.constraint=divergence",   "solver.name=eigen_bicgstab_ilut"};

} // namespace

TEST_CASE("a water run writes a complete run folder", "[run]") {
  const auto s =
      run("folder", {"particles.l0=0.01", "time.end=0.02", "output.snapshot_times=[0.0, 0.013]",
                     "output.timeseries_interval=0.005"});
  const fs::path folder = fs::path(MPSLAB_BINARY_DIR) / "test_runs/folder";
  CHECK(s["status"] == "completed");
  CHECK(s["counts"]["fluid"] == 200);
  CHECK(s["counts"]["wall"].get<int>() > 0);
  CHECK(s["timing"]["us_per_particle_step"].get<double>() > 0);
  // Each particle lists the neighbours within the larger radius, re_lap = 3.1 l0: about pi 3.1^2
  // = 30 in the bulk, fewer at walls and the surface.
  const double pairs = s["neighbours"]["pairs_per_particle"];
  CHECK(pairs > 10.0);
  CHECK(pairs < 31.0);
  CHECK(s["build"]["build_type"].is_string());
  CHECK_FALSE(s["build"]["openmp_wait"].get<std::string>().empty()); // the wait policy of the run
  CHECK(fs::exists(folder / "resolved.toml"));
  // The time series: header, rows at the interval, NaN for soil without soil.
  std::ifstream csv(folder / "timeseries.csv");
  std::string header, row, last;
  std::getline(csv, header);
  CHECK_THAT(header, Catch::StartsWith(
                         "t,dt,front_x,fluid_kinetic_energy,soil_kinetic_energy,ppe_iterations"));
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    last = row;
  }
  CHECK(rows == 5);
  CHECK_THAT(last, Catch::StartsWith("0.02,"));
  CHECK_THAT(last, Catch::Contains(",nan,"));
  // Snapshots at exactly 0 and 0.013 s, one .pvd series, well-formed VTK XML with every field.
  const std::string pvd = slurp(folder / "snapshot.pvd");
  CHECK_THAT(pvd, Catch::Contains("timestep=\"0.013\""));
  const std::string vtu = slurp(folder / "snapshot_0001.vtu");
  CHECK_THAT(vtu, Catch::Contains("<VTKFile type=\"UnstructuredGrid\""));
  const auto points = s["counts"]["total"].get<int>();
  CHECK_THAT(vtu, Catch::Contains("NumberOfPoints=\"" + std::to_string(points) + "\""));
  for (const char* field :
       {"kind", "diameter", "density", "pressure", "velocity", "group", "free_surface"})
    CHECK_THAT(vtu, Catch::Contains(std::string("Name=\"") + field + "\""));
  CHECK_THAT(vtu, Catch::EndsWith("</VTKFile>\n"));
}

TEST_CASE("coarse dam break follows Martin & Moyce (classic and EMPS)", "[run][regression]") {
  // l0 = a/10 is four times coarser than the experiment's target; the bounds are this resolution's.
  const auto classic = run("dam_classic", coarse_dam_break);
  const auto& v = classic["validation"];
  WARN("classic: rms " << v["martin_moyce_rms_rel_error"] << ", shifted "
                       << v["martin_moyce_shifted_rms_rel_error"] << " at dT "
                       << v["martin_moyce_best_shift"] << ", volume drift " << v["volume_drift"]
                       << ", front speed " << v["martin_moyce_front_speed_rel_error"]
                       << ", residual height " << v["martin_moyce_residual_rms_rel_error"]);
  CHECK(v["martin_moyce_rms_rel_error"].get<double>() < 0.25);
  CHECK(v["martin_moyce_shifted_rms_rel_error"].get<double>() < 0.08);
  // Twice (front speed) and three times (residual column) the a/40 targets of 5 %. A classic
  // Laplacian with half its coefficient gives +24 % and 170 % here (the water climbs the wall).
  CHECK(std::abs(v["martin_moyce_front_speed_rel_error"].get<double>()) < 0.10);
  CHECK(v["martin_moyce_residual_rms_rel_error"].get<double>() < 0.15);
  CHECK(std::abs(v["volume_drift"].get<double>()) < 0.05);
  CHECK(classic["escaped"] == 0);

  const auto e = run("dam_emps", coarse_dam_break + emps);
  const auto& w = e["validation"];
  WARN("EMPS: rms " << w["martin_moyce_rms_rel_error"] << ", shifted "
                    << w["martin_moyce_shifted_rms_rel_error"] << ", volume drift "
                    << w["volume_drift"] << ", area drift " << w["area_drift"] << ", front speed "
                    << w["martin_moyce_front_speed_rel_error"] << ", residual height "
                    << w["martin_moyce_residual_rms_rel_error"]);
  CHECK(w["martin_moyce_rms_rel_error"].get<double>() < 0.25);
  // Not bounded: the EMPS front speed, -27 % at this resolution (volume drift +19 %; the shifted
  // front error, 3.8 %, does not show it). docs/validation.md, "Dam break".
  CHECK(w["martin_moyce_residual_rms_rel_error"].get<double>() < 0.15);
  CHECK(std::abs(w["area_drift"].get<double>()) < 0.15);
}

TEST_CASE("coarse dam break with particle shifting (mixed source)", "[run][regression]") {
  // Measured at this resolution (build 325ceea): rms 0.095, shifted 0.035, area drift -6.2 % with
  // shifting against 0.094, 0.039, -4.7 % without; the bounds are those of the unshifted runs
  // above.
  const auto s = run("dam_mixed_shifting",
                     coarse_dam_break + std::vector<std::string>{"policies.constraint=mixed",
                                                                 "policies.shifting=fickian"});
  const auto& v = s["validation"];
  WARN("mixed + shifting: rms " << v["martin_moyce_rms_rel_error"] << ", shifted "
                                << v["martin_moyce_shifted_rms_rel_error"] << ", volume drift "
                                << v["volume_drift"] << ", area drift " << v["area_drift"]);
  CHECK(s["policies"]["shifting"] == "fickian");
  CHECK(v["martin_moyce_rms_rel_error"].get<double>() < 0.25);
  CHECK(v["martin_moyce_shifted_rms_rel_error"].get<double>() < 0.08);
  CHECK(std::abs(v["volume_drift"].get<double>()) < 0.05);
  CHECK(std::abs(v["area_drift"].get<double>()) < 0.15);
  CHECK(s["escaped"] == 0);
}

TEST_CASE("seed case, non-uniform grains: the front's impact on the pile is passed",
          "[run][regression]") {
  // With the instantaneous Laplacian every run of this model blows up when the front reaches the
  // pile (0.08-0.13 s for most piles): the projection overshoots beside the grains
  // (tests/methods/test_projection_near_grain.cpp). With the config's policies (inverse-square
  // Laplacian, area_covered, shifting, fluid kept off the soil) the front meets the pile at about
  // 0.08 s and the run goes on; measured soil kinetic energy to 0.2 s: 1.7-2.3 J/m over 5 piles,
  // against the water column's 88 J/m of potential energy (blow-ups reach 1e3 J/m and more).
  const auto s =
      run("seed_non_uniform_impact",
          {"time.end=0.2", "soil.perturbation=0.02", "soil.seed=1", "output.snapshot_times=[]"},
          "seed_comparison/non_uniform");
  WARN("non-uniform to 0.2 s: soil peak kinetic energy " << s["soil"]["peak_kinetic_energy"]
                                                         << " J/m, " << s["validation"]);
  CHECK(s["status"] == "completed");
  CHECK(s["policies"]["laplacian"] == "inverse_square");
  CHECK(s["soil"]["peak_kinetic_energy"].get<double>() < 10.0);
  CHECK(s["escaped"] == 0);
}

TEST_CASE("coarse hydrostatic tank: probe pressure near rho g h", "[run][regression]") {
  for (const std::string constraint : {"density", "divergence", "mixed"}) {
    const auto s = run("hydro_" + constraint,
                       {"particles.l0=0.01", "time.end=0.6", "output.hydrostatic_window=0.3",
                        "policies.constraint=" + constraint},
                       "hydrostatic");
    const auto& v = s["validation"];
    WARN(constraint << ": mean error " << v["hydrostatic_mean_rel_error"] << ", std "
                    << v["hydrostatic_std_rel"] << ", volume drift " << v["volume_drift"]);
    // Classic density-source MPS has the known spiky pressure here (std > 100 % of rho g h at l0 =
    // h/20): its mean is held to 30 %, the divergence and mixed sources to 10 % (measured: -17 %,
    // +2.7 %, +1.4 %).
    CHECK(std::abs(v["hydrostatic_mean_rel_error"].get<double>()) <
          (constraint == "density" ? 0.3 : 0.1));
  }
}

TEST_CASE("coarse hydrostatic tank with the mixed source: corrected_minimum keeps the probe quiet",
          "[run][regression]") {
  // Pressure noise in still water: with the classic gradient the tank's particles start to
  // move and the probe pressure with them; the corrective matrix on the p^ form (corrected_minimum)
  // keeps it near rho g h. Measured at l0 = h/20, 2 s, the last second: probe std 23.7 % (classic)
  // against 6.8 % (corrected_minimum), spurious kinetic energy 0.22 against 0.076 J/m, means +1.7 %
  // and -1.2 % (at l0 = 5 mm, 3 s, experiments/hydrostatic/README.md: 51.7 % against 1.8 %).
  const std::vector<std::string> coarse{"particles.l0=0.01", "time.end=2.0",
                                        "output.hydrostatic_window=1.0",
                                        "policies.constraint=mixed", "output.snapshot_times=[]"};
  const auto classic = run("hydro_mixed_classic_2s", coarse, "hydrostatic");
  const auto corrected =
      run("hydro_mixed_corrected_minimum_2s",
          coarse + std::vector<std::string>{"policies.gradient=corrected_minimum"}, "hydrostatic");
  const auto& a = classic["validation"];
  const auto& b = corrected["validation"];
  WARN("classic: mean " << a["hydrostatic_mean_rel_error"] << ", std " << a["hydrostatic_std_rel"]
                        << "; corrected_minimum: mean " << b["hydrostatic_mean_rel_error"]
                        << ", std " << b["hydrostatic_std_rel"]);
  CHECK(corrected["policies"]["gradient"] == "corrected_minimum");
  CHECK(b["hydrostatic_std_rel"].get<double>() < 0.12);
  CHECK(b["hydrostatic_std_rel"].get<double>() < 0.5 * a["hydrostatic_std_rel"].get<double>());
  CHECK(std::abs(b["hydrostatic_mean_rel_error"].get<double>()) < 0.05);
  CHECK(b["spurious_kinetic_energy"].get<double>() < a["spurious_kinetic_energy"].get<double>());
}

TEST_CASE("coarse hydrostatic tank: p = 0 at the interface removes the half-spacing offset",
          "[run][regression]") {
  // With p = 0 on the surface particles' centres the probe reads low by about rho g l0 / 2; with
  // policies.surface_pressure = interface (methods/surface_pressure.hpp) p = 0 sits at H_eff.
  // Measured at l0 = h/20, 2 s, the last second, mixed source, corrected_minimum, inverse-square
  // Laplacian: mean -1.7 % (particle) against +0.5 % (interface), std 2.8 % and 3.6 % (at l0 =
  // 5 mm, 3 s, experiments/hydrostatic/README.md: +0.1 % / 0.9 % with interface).
  const std::vector<std::string> coarse{"particles.l0=0.01",
                                        "time.end=2.0",
                                        "output.hydrostatic_window=1.0",
                                        "policies.constraint=mixed",
                                        "output.snapshot_times=[]",
                                        "policies.gradient=corrected_minimum",
                                        "policies.laplacian=inverse_square",
                                        "solver.name=pcg_symmetrised_mic"};
  const auto particle = run("hydro_surface_particle_2s", coarse, "hydrostatic");
  const auto interface =
      run("hydro_surface_interface_2s",
          coarse + std::vector<std::string>{"policies.surface_pressure=interface"}, "hydrostatic");
  const auto& a = particle["validation"];
  const auto& b = interface["validation"];
  WARN("particle: mean " << a["hydrostatic_mean_rel_error"] << ", std " << a["hydrostatic_std_rel"]
                         << "; interface: mean " << b["hydrostatic_mean_rel_error"] << ", std "
                         << b["hydrostatic_std_rel"]);
  CHECK(interface["policies"]["surface_pressure"] == "interface");
  const double mean_particle = a["hydrostatic_mean_rel_error"].get<double>();
  const double mean_interface = b["hydrostatic_mean_rel_error"].get<double>();
  CHECK(mean_particle < -0.01);
  CHECK(std::abs(mean_interface) < 0.01);
  CHECK(std::abs(mean_interface) < 0.5 * std::abs(mean_particle));
  CHECK(b["hydrostatic_std_rel"].get<double>() < 0.07);
  CHECK(std::abs(b["volume_drift"].get<double>()) < 0.01);
}

TEST_CASE("time.alternate_threads times blocks on 1 and on all threads apart", "[run]") {
  // A tiny run (40 steps): two threads do not oversubscribe the cores for long.
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  RunConfig c =
      load_config(std::string(MPSLAB_SOURCE_DIR) + "/experiments/dam_break/dam_break.toml",
                  {"particles.l0=0.01", "time.max_steps=40", "time.alternate_threads=10",
                   "output.snapshot_times=[]"});
  c.output.progress = false;
  const std::string folder = std::string(MPSLAB_BINARY_DIR) + "/test_runs/alternating";
  fs::remove_all(folder);
  const RunOutcome outcome = run_simulation(c, folder);
  const int after = omp_get_max_threads();
  omp_set_num_threads(before);
  REQUIRE(outcome.exit_code == 0);
  CHECK(after == 2); // restored after the 1-thread blocks
  const auto s = nlohmann::json::parse(slurp(fs::path(folder) / "summary.json"));
  CHECK(s["steps"] == 40);
  CHECK(s["timing"]["threads"] == 2);
  const auto& a = s["timing"]["alternating"];
  CHECK(a["threads"] == 2);
  CHECK(a["steps_1"] == 20);
  CHECK(a["steps_T"] == 20);
  CHECK(a["pairs"] == 2);
  CHECK(a["us_per_particle_step_1"].get<double>() > 0);
  CHECK(a["us_per_particle_step_T"].get<double>() > 0);
  const double q1 = a["speedup_quartiles"][0], q3 = a["speedup_quartiles"][1];
  CHECK(q1 <= a["speedup_median"].get<double>());
  CHECK(a["speedup_median"].get<double>() <= q3);
  // Off by default: no such entry.
  const auto plain =
      run("alternating_off", {"particles.l0=0.01", "time.max_steps=5", "output.snapshot_times=[]"});
  CHECK_FALSE(plain["timing"].contains("alternating"));
}
