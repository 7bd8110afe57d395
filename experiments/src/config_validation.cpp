#include "experiments/src/config_validation.hpp"

#include "experiments/src/step_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mpslab {

void validate_config(const RunConfig& c, const ConfigFailure& fail) {
  const auto& g = c.geometry;
  const double l0 = c.particles.l0;
  if (g.column_width > g.tank_width)
    fail("geometry.column_width",
         fmt::format("expected a column no wider than the tank ({} m), got {} m", g.tank_width,
                     g.column_width));
  if (g.column_height > g.tank_height)
    fail("geometry.column_height",
         fmt::format("expected a column no higher than the tank ({} m), got {} m", g.tank_height,
                     g.column_height));
  if (g.tank_width < 2 * l0 || g.tank_height < 2 * l0)
    fail("particles.l0", fmt::format("expected l0 small against the tank ({} x {} m), got {} m",
                                     g.tank_width, g.tank_height, l0));
  if (c.particles.file.empty()) {
    const double cells = (g.tank_width / l0) * (g.tank_height / l0);
    if (cells > 5e7)
      fail("particles.l0",
           fmt::format("expected at most 5e7 lattice cells in the tank, l0 = {} m gives {:.3g}", l0,
                       cells));
  }
  if (c.particles.file.empty() && (g.column_width < l0 || g.column_height < l0))
    fail(g.column_width < l0 ? "geometry.column_width" : "geometry.column_height",
         fmt::format("expected a water column at least l0 = {} m wide and high (the builders "
                     "make the water from it), got {} x {} m",
                     l0, g.column_width, g.column_height));
  if (!c.particles.file.empty() && c.soil.model != "none")
    fail("soil.model", fmt::format("expected soil.model = 'none' with particles.file (the file "
                                   "gives the soil), got '{}'",
                                   c.soil.model));
  validate_time_and_output(c, fail);
  for (const auto& [key, re] : {std::pair{"policies.re_n", c.policies.re_n},
                                std::pair{"policies.re_lap", c.policies.re_lap}})
    if (re < 1.5)
      fail(key, fmt::format("expected an interaction radius of at least 1.5 l0 (within 1 l0 a "
                            "particle has no neighbour of non-zero weight), got {}",
                            re));
  const auto& s = c.soil;
  if (s.model != "none") {
    if (s.rows.empty())
      fail("soil.rows", "expected at least one row of grains");
    // A free pile must not overhang; a held bed may alternate its rows (n, n - 1, n, ...).
    for (std::size_t r = 1; r < s.rows.size(); ++r)
      if (s.rows[r] > s.rows[r - 1] && !s.fixed)
        fail("soil.rows", "expected rows that do not grow upwards (a pile, bottom row first; "
                          "only a held bed, soil.fixed = true, may widen upwards)");
    const double pitch = s.diameter * (1 + s.gap);
    const int widest = *std::max_element(s.rows.begin(), s.rows.end());
    const double width = (widest - 1) * pitch + s.diameter;
    if (s.centre_x - width / 2 < 0 || s.centre_x + width / 2 > g.tank_width)
      fail("soil.centre_x",
           fmt::format("expected the pile ({} m wide) inside the tank (0 to {} m), centred at {} m",
                       width, g.tank_width, s.centre_x));
    const double height = s.diameter + (s.rows.size() - 1) * pitch * std::sqrt(3.0) / 2;
    if (height > g.tank_height)
      fail("soil.rows", "expected a pile lower than the tank");
    if (s.base_y + height > g.tank_height)
      fail("soil.base_y",
           fmt::format("expected the pile ({:.4g} m high from base_y = {:.4g} m) inside the tank "
                       "(0 to {:.4g} m): expected base_y <= {:.4g} m",
                       height, s.base_y, g.tank_height, g.tank_height - height));
    if (s.diameter < l0)
      fail("soil.diameter", fmt::format("expected a grain at least l0 = {} m across", l0));
    // Under the uniform radius a grain sees its fluid only within re l0 of its centre, and the
    // fluid starts (L + l0) / 2 from it: beyond that the grain has no operators.
    const double reach = std::min(c.policies.re_n, c.policies.re_lap) * l0;
    if (s.model == "grains" && c.policies.radius == "uniform" && (s.diameter + l0) / 2 >= reach)
      fail("policies.radius",
           fmt::format("policies.radius = 'uniform' gives a grain of {} m no fluid neighbour (its "
                       "fluid starts {} m from its centre, beyond re l0 = {} m): expected "
                       "radius = 'averaged' for grains this much larger than l0",
                       s.diameter, (s.diameter + l0) / 2, reach));
    if (s.model == "groups" && !(s.member_diameter <= s.diameter / 3 * (1 + 1e-9)))
      fail("soil.member_diameter",
           fmt::format("expected a group of at least one ring of members inside the grain: "
                       "member_diameter <= diameter / 3 = {} m, got {} m",
                       s.diameter / 3, s.member_diameter));
  }
  for (const auto& p : c.probes)
    if (p.x < 0 || p.x > g.tank_width || p.y < 0 || p.y > g.tank_height)
      fail("probes", fmt::format("probe '{}' at ({}, {}) m: expected a point inside the tank (x "
                                 "from 0 to {} m, y from 0 to {} m)",
                                 p.name, p.x, p.y, g.tank_width, g.tank_height));
  if (!c.solver.petsc_options.empty() && c.solver.name.rfind("petsc", 0) != 0)
    fail("solver.petsc_options",
         fmt::format("expected no PETSc options with solver.name = '{}' (they apply to the petsc "
                     "solvers only)",
                     c.solver.name));
  // A probe's name is a column of timeseries.csv ("p_<name>"): a comma, a quote or a line break
  // would shift every column after it.
  for (const auto& p : c.probes)
    if (p.name.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
        std::string::npos)
      fail("probes", fmt::format("probe name '{}': expected letters, digits, '_', '-' or '.' (it "
                                 "names a column of timeseries.csv)",
                                 p.name));
  for (std::size_t i = 0; i < c.probes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (c.probes[i].name == c.probes[j].name)
        fail("probes",
             fmt::format("expected unique probe names, '{}' appears twice", c.probes[i].name));
  if (const PolicyConflict conflict = policy_conflict(mps_settings(c, 0.0)); !conflict.key.empty())
    fail(conflict.key, conflict.message);
  if (const std::string why = petsc_option_conflict(c); !why.empty())
    fail("solver.petsc_options", why);
  if (c.solver.tolerance >= 1.0)
    fail("solver.tolerance", "expected a relative tolerance below 1");
  // Double precision carries about 16 digits; rounding in the matrix-vector products leaves a
  // relative residual of some 1e-15 that no iteration removes.
  if (c.solver.tolerance < 1e-14)
    fail("solver.tolerance",
         fmt::format("expected a relative tolerance >= 1e-14 (a double-precision residual stalls "
                     "near 1e-15), got {:g}",
                     c.solver.tolerance));
}

} // namespace mpslab
