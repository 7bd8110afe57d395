// Bounds on gravity, the time step and the outputs that keep a run physical and finite in steps,
// rows, columns and files (docs/architecture.md "Reliability design"): an output interval far below
// the time step, or a fixed step of picoseconds, would never end or fill the disk.
#include "experiments/src/config_validation.hpp"

#include <fmt/format.h>

namespace mpslab {

void validate_time_and_output(const RunConfig& c, const ConfigFailure& fail) {
  if (c.gravity < 0 || c.gravity > 100)
    fail("gravity", fmt::format("expected the downward acceleration in m/s^2, from 0 to 100 (a "
                                "negative value would point up), got {}",
                                c.gravity));
  const auto& t = c.time;
  const auto& o = c.output;
  if (t.dt_max < min_time_step)
    fail("time.dt_max", fmt::format("expected dt_max >= {:g} s", min_time_step));
  if (!t.adaptive && t.dt < min_time_step)
    fail("time.dt", fmt::format("expected a fixed dt >= {:g} s, got {:g} s", min_time_step, t.dt));
  // A fixed dt takes end / dt steps; an adaptive one never exceeds dt_max, so at least end /
  // dt_max.
  const double step_bound = t.adaptive ? t.dt_max : t.dt;
  if (t.max_steps == 0 && t.end / step_bound > max_steps)
    fail(t.adaptive ? "time.dt_max" : "time.dt",
         fmt::format("expected at most {:g} steps (time.end / {}), got {:.3g} with {} = {:g} s and "
                     "end = {:g} s: expected {} >= {:g} s, or time.max_steps",
                     max_steps, t.adaptive ? "dt_max" : "dt", t.end / step_bound,
                     t.adaptive ? "dt_max" : "dt", step_bound, t.end, t.adaptive ? "dt_max" : "dt",
                     t.end / max_steps));
  if (o.timeseries_interval < min_time_step || t.end / o.timeseries_interval > max_series_rows)
    fail("output.timeseries_interval",
         fmt::format("expected at most {:g} rows over time.end = {:g} s and an interval >= {:g} s: "
                     "expected timeseries_interval >= {:g} s, got {:g} s",
                     max_series_rows, t.end, min_time_step,
                     std::max(min_time_step, t.end / max_series_rows), o.timeseries_interval));
  if (o.snapshot_interval > 0 &&
      (o.snapshot_interval < min_time_step || t.end / o.snapshot_interval > max_snapshots))
    fail("output.snapshot_interval",
         fmt::format("expected at most {:g} snapshots over time.end = {:g} s: expected "
                     "snapshot_interval = 0 (none) or >= {:g} s, got {:g} s",
                     max_snapshots, t.end, std::max(min_time_step, t.end / max_snapshots),
                     o.snapshot_interval));
  if (static_cast<double>(c.probes.size()) > max_probes)
    fail("probes", fmt::format("expected at most {:g} probes (each is a column of every "
                               "time-series row and a neighbour search), got {}",
                               max_probes, c.probes.size()));
  if (static_cast<double>(o.snapshot_times.size()) > max_snapshots)
    fail("output.snapshot_times", fmt::format("expected at most {:g} snapshot times, got {}",
                                              max_snapshots, o.snapshot_times.size()));
}

} // namespace mpslab
