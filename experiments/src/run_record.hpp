// What a run records for its summary.json: counts, per-step solver figures, the time series it
// wrote, timings, and the validation metrics computed from them (Martin & Moyce front, hydrostatic
// residual column, hydrostatic probe, volume drift, soil settling). Written atomically at the end,
// with "status" completed or failed.
#pragma once

#include "experiments/src/config.hpp"
#include "methods/mps_step.hpp"
#include "methods/state_archive.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mpslab {

class SoilCoupling;

// Columns of timeseries.csv, in the order the runner writes them; the probes' pressures follow.
namespace series {
constexpr std::size_t t = 0, dt = 1, front_x = 2, fluid_kinetic_energy = 3, soil_kinetic_energy = 4,
                      ppe_iterations = 5, ppe_residual = 6, ppe_unknowns = 7, surface_particles = 8,
                      fluid_particles = 9, escaped = 10, isolated_fluid_fraction = 11,
                      soil_water_force_y = 12, residual_height = 13, first_probe = 14;
} // namespace series

struct RunTotals {
  double simulated_time;
  long steps;
  std::size_t escaped;
  std::size_t wall_reflections;
  double wall_time_s;
  double step_loop_s;
  double output_s;
  double particle_steps;
  double initial_fluid_area;
  double soil_s; // wall time in the soil integrator
};

class RunRecord {
public:
  RunRecord(const RunConfig& config, const ParticleCloud<2>& initial);
  void describe_solver(const MpsStep<2>& step);
  void add_step(const StepReport& report, double dt);
  void add_row(const std::vector<double>& row) { rows_.push_back(row); }
  void warn(const std::string& message);
  // summary.json timing.<key> (after finish); a null value is left out.
  void add_timing(const std::string& key, const nlohmann::json& value);
  void finish(const ParticleCloud<2>& cloud, const MpsStep<2>& step, const SoilCoupling& soil,
              const RunTotals& totals);
  void write_summary(const std::string& path, const std::string& status, const std::string& reason);
  const nlohmann::json& summary() const { return summary_; }
  void save(StateWriter& out) const;
  void load(StateReader& in);

private:
  void validation(const ParticleCloud<2>& cloud, const MpsStep<2>& step, const RunTotals& totals);
  void soil_metrics(const SoilCoupling& soil);

  RunConfig config_;
  nlohmann::json summary_;
  std::vector<std::vector<double>>
      rows_; // t, dt, front_x, fluid KE, soil KE, ... as in timeseries.csv
  double initial_top_ = 0.0;
  long iterations_ = 0, max_iterations_ = 0, not_converged_ = 0, rebuilds_ = 0, steps_ = 0;
  double max_residual_ = 0.0, unknowns_ = 0.0, dt_min_ = 1e300, dt_max_ = 0.0, pairs_ = 0.0;
  std::size_t warnings_ = 0;
};

} // namespace mpslab
