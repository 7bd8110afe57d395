// The soil's part of summary.json (run_record.hpp): its energy and settle times, travel, overlaps
// and the water's vertical force on it against its buoyancy.
#include "experiments/src/json_text.hpp"
#include "experiments/src/run_record.hpp"
#include "experiments/src/soil_coupling.hpp"
#include "experiments/src/soil_settling.hpp"

#include <cmath>

namespace mpslab {

void RunRecord::soil_metrics(const SoilCoupling& soil) {
  if (!soil.active())
    return;
  std::vector<double> t, e;
  for (const auto& row : rows_) {
    t.push_back(row[series::t]);
    e.push_back(row[series::soil_kinetic_energy]);
  }
  const SettlingFigures s = settling_figures(t, e, 0.1);
  auto& j = summary_["soil"];
  j["peak_kinetic_energy"] = json_number(s.peak);
  j["kinetic_energy_at_release"] = json_number(e.empty() ? 0.0 : e.front());
  j["settle_time_s"] = json_number(s.relative_1pct.time);
  j["settled"] = s.relative_1pct.settled;
  j["settle_time_5pct_s"] = json_number(s.relative_5pct.time);
  j["settled_5pct"] = s.relative_5pct.settled;
  j["settle_time_abs_s"] = json_number(s.absolute.time);
  j["settled_abs"] = s.absolute.settled;
  j["settle_threshold_abs"] = absolute_settle_threshold;
  j["settle_hold_s"] = s.hold;
  j["centroid_travel_m"] = json_number(soil.centroid_travel());
  j["max_overlap_m"] = soil.integrator()->max_overlap();
  j["max_overlap_fraction"] = soil.integrator()->max_relative_overlap();
  j["fixed"] = soil.integrator()->fixed();
  j["displaced_volume_m2"] = soil.displaced_volume();
  // The water's vertical force on the soil, averaged over the steps of the last half of the run,
  // against the buoyancy rho_f g V of the displaced volume.
  const double force = soil.late_vertical_water_force();
  const double buoyancy = config_.fluid.density * config_.gravity * soil.displaced_volume();
  auto& v = summary_["validation"];
  v["soil_vertical_force_mean_n_per_m"] = json_number(force);
  v["soil_buoyancy_n_per_m"] = buoyancy;
  v["soil_vertical_force_ratio"] = json_number(buoyancy > 0 ? force / buoyancy : NAN);
  v["soil_vertical_force_ratio_stderr"] =
      json_number(buoyancy > 0 ? soil.late_vertical_water_force_stderr() / buoyancy : NAN);
  j["dt_dem_s"] = soil.integrator()->dt_dem();
  j["contact_duration_s"] = soil.integrator()->contact_duration();
  j["dem_substeps"] = soil.integrator()->substeps();
}

} // namespace mpslab
