#include "experiments/src/run_outputs.hpp"

#include "experiments/src/dam_break_validation.hpp"
#include "experiments/src/metrics.hpp"
#include "linear_solvers/matrix_market.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mpslab {

std::vector<std::string> series_columns(const RunConfig& config) {
  std::vector<std::string> columns{"t",
                                   "dt",
                                   "front_x",
                                   "fluid_kinetic_energy",
                                   "soil_kinetic_energy",
                                   "ppe_iterations",
                                   "ppe_residual",
                                   "ppe_unknowns",
                                   "surface_particles",
                                   "fluid_particles",
                                   "escaped",
                                   "isolated_fluid_fraction",
                                   "soil_water_force_y",
                                   "residual_height"};
  for (const auto& p : config.probes)
    columns.push_back("p_" + p.name);
  return columns;
}

std::vector<double> series_row(const RunConfig& config, const ParticleCloud<2>& cloud,
                               const SoilCoupling& soil, const StepReport& last,
                               std::size_t escaped, double t, double dt) {
  const double l0 = config.particles.l0, re = config.policies.re_n * l0;
  std::vector<double> row{t,
                          dt,
                          front_position(cloud, l0),
                          kinetic_energy(cloud, ParticleKind::fluid),
                          soil.kinetic_energy(),
                          static_cast<double>(last.solve.iterations),
                          last.solve.relative_residual,
                          static_cast<double>(last.unknowns),
                          static_cast<double>(last.surface),
                          static_cast<double>(cloud.count(ParticleKind::fluid)),
                          static_cast<double>(escaped),
                          isolated_fluid_fraction(cloud, re),
                          soil.water_force().y(),
                          residual_height(cloud, l0)};
  for (const auto& p : config.probes)
    row.push_back(probe_pressure(cloud, Vec<2>(p.x, p.y), re, l0));
  return row;
}

void write_due_snapshots(SnapshotWriter& snapshots, const std::vector<double>& times,
                         std::size_t& next, const ParticleCloud<2>& cloud, const MpsStep<2>& step,
                         double t) {
  while (next < times.size() && times[next] <= t + 1e-9) {
    std::vector<double> surface(cloud.size(), NAN); // NaN before the first free-surface test
    if (step.surface().size() == cloud.size())
      surface.assign(step.surface().begin(), step.surface().end());
    snapshots.write(cloud, t, {{"free_surface", surface}});
    ++next;
  }
}

std::vector<double> snapshot_times(const OutputConfig& output, double end) {
  std::vector<double> times = output.snapshot_times;
  if (output.snapshot_interval > 0)
    for (double t = 0; t <= end + 1e-12; t += output.snapshot_interval)
      times.push_back(t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(),
                          [](double a, double b) { return std::abs(a - b) < 1e-12; }),
              times.end());
  return times;
}

void dump_ppe_system(const std::string& folder, const MpsStep<2>& step) {
  write_matrix_market(folder + "/ppe_A.mtx", step.last_system().A, step.last_system().symmetry);
  write_matrix_market_vector(folder + "/ppe_b.mtx", step.last_system().b);
  const auto& order = step.last_system().lattice_order;
  write_matrix_market_vector(
      folder + "/ppe_order.mtx",
      Eigen::VectorXi::Map(order.data(), static_cast<Eigen::Index>(order.size())).cast<double>());
}

std::vector<Vec<2>> fluid_positions(const ParticleCloud<2>& cloud) {
  std::vector<Vec<2>> x;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::fluid)
      x.push_back(cloud.position[i]);
  return x;
}

void close_outputs(TimeSeriesWriter& series, SoilCoupling& soil, RunOutcome& outcome) {
  if (outcome.exit_code == 0) {
    series.close();
    soil.close();
    return;
  }
  try {
    series.close();
    soil.close();
  } catch (const std::exception& e) {
    outcome.message += fmt::format(" (and then: {})", e.what());
  }
}

} // namespace mpslab
