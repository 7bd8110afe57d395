#include "experiments/src/run_record.hpp"

#include "experiments/src/build_info.hpp"
#include "experiments/src/dam_break_validation.hpp"
#include "experiments/src/json_text.hpp"
#include "experiments/src/metrics.hpp"
#include "experiments/src/openmp_wait.hpp"
#include "experiments/src/output_files.hpp"
#include "experiments/src/soil_coupling.hpp"
#include "operators/alpha_shape.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <omp.h>
#include <set>

namespace mpslab {

RunRecord::RunRecord(const RunConfig& config, const ParticleCloud<2>& initial) : config_(config) {
  std::set<int> groups;
  for (std::size_t i = 0; i < initial.size(); ++i) {
    if (initial.group[i] >= 0)
      groups.insert(initial.group[i]);
    if (initial.kind[i] == ParticleKind::fluid)
      initial_top_ = std::max(initial_top_, initial.position[i].y());
  }
  summary_["config"] = config.name;
  summary_["counts"] = {{"fluid", initial.count(ParticleKind::fluid)},
                        {"soil", initial.count(ParticleKind::soil)},
                        {"wall", initial.count(ParticleKind::wall)},
                        {"dummy", initial.count(ParticleKind::dummy)},
                        {"groups", groups.size()},
                        {"total", initial.size()}};
  const BuildInfo b = build_info();
  summary_["build"] = {{"version", b.version},
                       {"git_revision", b.git_revision},
                       {"compiler", b.compiler},
                       {"build_type", b.build_type},
                       {"openmp_wait", openmp_wait_policy()}};
  const auto& p = config.policies;
  summary_["policies"] = {{"radius", p.radius},
                          {"weight", p.weight},
                          {"gradient", p.gradient},
                          {"divergence", p.divergence},
                          {"laplacian", p.laplacian},
                          {"free_surface", p.free_surface},
                          {"constraint", p.constraint},
                          {"collision", p.collision},
                          {"ppe_density", p.ppe_density},
                          {"negative_pressure", p.negative_pressure},
                          {"surface_pressure", p.surface_pressure},
                          {"soil_pressure", p.soil_pressure},
                          {"soil_boundary", p.soil_boundary},
                          {"shifting", p.shifting},
                          {"wall_penetration", p.wall_penetration},
                          {"re_n", p.re_n},
                          {"re_lap", p.re_lap}};
}

void RunRecord::describe_solver(const MpsStep<2>& step) {
  summary_["ppe"]["solver"] = config_.solver.name;
  summary_["ppe"]["symmetry"] =
      step.symmetry() == MatrixSymmetry::symmetric ? "symmetric" : "general";
}

void RunRecord::add_step(const StepReport& r, double dt) {
  ++steps_;
  iterations_ += r.solve.iterations;
  max_iterations_ = std::max<long>(max_iterations_, r.solve.iterations);
  max_residual_ = std::max(max_residual_, r.solve.relative_residual);
  not_converged_ += !r.solve.converged;
  rebuilds_ += r.neighbour_rebuilt;
  unknowns_ += static_cast<double>(r.unknowns);
  pairs_ += static_cast<double>(r.neighbour_pairs);
  dt_min_ = std::min(dt_min_, dt);
  dt_max_ = std::max(dt_max_, dt);
}

void RunRecord::warn(const std::string& message) {
  if (warnings_++ < 20)
    std::cerr << "warning: " << message << "\n";
}

void RunRecord::add_timing(const std::string& key, const nlohmann::json& value) {
  if (!value.is_null())
    summary_["timing"][key] = value;
}

void RunRecord::finish(const ParticleCloud<2>& cloud, const MpsStep<2>& step,
                       const SoilCoupling& soil, const RunTotals& t) {
  summary_["steps"] = t.steps;
  summary_["simulated_time"] = t.simulated_time;
  summary_["escaped"] = t.escaped;
  summary_["wall_reflections"] = t.wall_reflections;
  summary_["wall_time_s"] = t.wall_time_s;
  summary_["dt"] = {{"min", json_number(steps_ ? dt_min_ : NAN)}, {"max", json_number(dt_max_)}};
  const PhaseTimes& ph = step.times();
  summary_["timing"] = {
      {"neighbours", ph.neighbours},
      {"surface", ph.surface},
      {"shifting", ph.shifting},
      {"explicit", ph.explicit_step},
      {"collision", ph.collision},
      {"assembly", ph.assembly},
      {"solve", ph.solve},
      {"correction", ph.correction},
      {"dem", t.soil_s},
      {"output", t.output_s},
      {"step_loop", t.step_loop_s},
      {"us_per_particle_step",
       json_number(t.particle_steps > 0 ? 1e6 * t.step_loop_s / t.particle_steps : NAN)},
      {"threads", omp_get_max_threads()}};
  auto& ppe = summary_["ppe"];
  ppe["iterations_mean"] = json_number(steps_ ? static_cast<double>(iterations_) / steps_ : NAN);
  ppe["iterations_max"] = max_iterations_;
  ppe["residual_max"] = max_residual_;
  ppe["unknowns_mean"] = json_number(steps_ ? unknowns_ / steps_ : NAN);
  ppe["not_converged_steps"] = not_converged_;
  ppe["neighbour_rebuilds"] = rebuilds_;
  ppe["describe"] = step.solver_description();
  // The neighbour list (after each step's last update): the pair count, mean over the steps, and
  // per particle of the final cloud.
  const double pairs = steps_ ? pairs_ / steps_ : NAN;
  summary_["neighbours"] = {
      {"pairs_mean", json_number(pairs)},
      {"pairs_per_particle",
       json_number(cloud.size() ? pairs / static_cast<double>(cloud.size()) : NAN)}};
  validation(cloud, step, t);
  soil_metrics(soil);
}

void RunRecord::validation(const ParticleCloud<2>& cloud, const MpsStep<2>& step,
                           const RunTotals& totals) {
  auto& v = summary_["validation"];
  const double l0 = config_.particles.l0;
  // Volume drift: mean n/n0 - 1 over interior fluid of the last step, and the alpha-shape area of
  // the fluid.
  double drift = 0.0;
  long interior = 0;
  const auto& n = step.number_density();
  const auto& surface = step.surface();
  for (std::size_t i = 0; i < cloud.size() && i < n.size(); ++i)
    if (cloud.kind[i] == ParticleKind::fluid && !surface[i] && step.reference().n0[i] > 0) {
      drift += n[i] / step.reference().n0[i] - 1.0;
      ++interior;
    }
  v["volume_drift"] = json_number(interior ? drift / interior : NAN);
  std::vector<Vec<2>> fluid;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::fluid)
      fluid.push_back(cloud.position[i]);
  const double area = alpha_shape_area(
      fluid, std::get<AlphaShapeSurface>(config_.policies.parameters).alpha_radius * l0);
  v["area_drift"] =
      json_number(totals.initial_fluid_area > 0 ? area / totals.initial_fluid_area - 1.0 : NAN);
  // Spray: the fraction of fluid particles with no fluid neighbour within re_n l0, over the rows.
  double spray_max = 0.0, spray_sum = 0.0;
  for (const auto& row : rows_) {
    spray_max = std::max(spray_max, row[series::isolated_fluid_fraction]);
    spray_sum += row[series::isolated_fluid_fraction];
  }
  v["isolated_fluid_fraction_max"] = json_number(rows_.empty() ? NAN : spray_max);
  v["isolated_fluid_fraction_mean"] =
      json_number(rows_.empty() ? NAN : spray_sum / static_cast<double>(rows_.size()));

  martin_moyce_validation(config_, rows_, v);
  // Hydrostatic tank: the first probe, time-averaged over the last window, against rho g (H_eff -
  // y).
  if (!config_.probes.empty() &&
      config_.geometry.column_width >= config_.geometry.tank_width - 1e-9) {
    const auto& probe = config_.probes.front();
    const double expected =
        config_.fluid.density * config_.gravity * (initial_top_ + 0.5 * l0 - probe.y);
    const double from = totals.simulated_time - config_.output.hydrostatic_window;
    double sum = 0, sum2 = 0, energy = 0;
    long count = 0;
    for (const auto& row : rows_)
      if (row[series::t] >= from - 1e-9 && std::isfinite(row[series::first_probe])) {
        sum += row[series::first_probe];
        sum2 += row[series::first_probe] * row[series::first_probe];
        energy += row[series::fluid_kinetic_energy];
        ++count;
      }
    if (count > 1 && expected > 0) {
      const double mean = sum / count;
      const double var = std::max(0.0, sum2 / count - mean * mean);
      v["hydrostatic_expected_pa"] = expected;
      v["hydrostatic_mean_pa"] = mean;
      v["hydrostatic_mean_rel_error"] = (mean - expected) / expected;
      v["hydrostatic_std_rel"] = std::sqrt(var) / expected;
      v["spurious_kinetic_energy"] = energy / count;
    }
  }
}

void RunRecord::save(StateWriter& out) const {
  out.put(valid_utf8(summary_).dump());
  out.put(rows_);
  for (long x : {iterations_, max_iterations_, not_converged_, rebuilds_, steps_})
    out.put(x);
  for (double x : {initial_top_, max_residual_, unknowns_, dt_min_, dt_max_, pairs_})
    out.put(x);
  out.put(warnings_);
}

void RunRecord::load(StateReader& in) {
  std::string summary;
  in.get(summary);
  summary_ = nlohmann::json::parse(summary);
  in.get(rows_);
  for (long* x : {&iterations_, &max_iterations_, &not_converged_, &rebuilds_, &steps_})
    in.get(*x);
  for (double* x : {&initial_top_, &max_residual_, &unknowns_, &dt_min_, &dt_max_, &pairs_})
    in.get(*x);
  in.get(warnings_);
}

void RunRecord::write_summary(const std::string& path, const std::string& status,
                              const std::string& reason) {
  summary_["status"] = status;
  if (!reason.empty())
    summary_["reason"] = reason;
  // Names that are not UTF-8 (a config file's stem, a path in the reason) are written with '?'.
  write_file_atomically(path, valid_utf8(summary_).dump(2) + "\n");
}

} // namespace mpslab
