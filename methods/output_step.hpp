// The time step that lands on the next output time (a time-series row or a snapshot) without a
// sliver. With left = t_out - t and dt the step the Courant limit and dt_max allow:
//
//   left <= dt         ->  left        (the last step to t_out)
//   dt < left < 2 dt   ->  left / 2    (two equal steps instead of dt and a remainder)
//   left >= 2 dt       ->  dt
//
// Clipping dt to left alone leaves, whenever the Courant step does not divide the output interval,
// a last step of any size down to round-off. The density source of the PPE, (1/dt^2)(n* - n0)/n0
// (Koshizuka & Oka 1996, methods/density_constraint.hpp), asks such a step to remove the whole
// density error, and the velocity correction grows as 1/dt: in the dam break at l0 = a/40,
// dt_max 2.5e-4 s, a step of 9.5e-7 s before an output time gave pressures of 4.7e7 Pa over 1,392
// fluid particles and the run broke up (reports/dam_break/breakup.md). With the equal halves a
// Courant-limited step is never shorter than half the Courant step, except for the very last step
// of a run. Where dt divides the interval (a run at dt_max) the steps are those of plain clipping,
// bit for bit: the tolerance keeps round-off from halving a step that is exactly dt, and a
// remainder below it (at most 1e-9 dt) is the one plain clipping leaves too.
#pragma once

namespace mpslab {

inline double step_to_output(double dt, double left) {
  constexpr double tolerance = 1e-9; // relative
  if (left <= dt * (1.0 + tolerance))
    return left < dt ? left : dt; // a remainder within the tolerance is left to the next step
  if (left < 2.0 * dt * (1.0 - tolerance))
    return 0.5 * left;
  return dt;
}

} // namespace mpslab
