#!/usr/bin/python3
# Fed by experiments/seed_comparison/run: reads the run folders of one case of the factorial design and writes
# factorial.md, which factor moves each metric. Each effect is a contrast of per-cell statistics, with a 95 %
# percentile-bootstrap interval (the runs of every cell resampled; B. Efron and R. J. Tibshirani, "An Introduction to
# the Bootstrap", Chapman & Hall, 1993) and, for a difference of two cells, the permutation-test p-value:
#   soil:          groups vs grains (difference, or ratio for the energy and the cost), in one water model and density;
#   water:         another water model - EMPS water, for one soil model (and density);
#   density:       buoyancy matched - mass matched, for the groups in one water model;
#   soil x water:  the soil effect in a water model minus the soil effect in EMPS water (mass matched);
#   density x water: the density effect in a water model minus that in EMPS water.
# The per-cell statistics: the restricted mean settle time at both thresholds (failed and unsettled runs censored), and
# over the completed runs the median peak soil energy and median wall time (as ratios) and the median centroid travel
# and roughness (as differences). Cells whose runs all failed are left out of the effects and named.
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ensemble_statistics import RNG_SEED, compare, restricted_mean  # noqa: E402
from run_figures import case_end, fmt, header, open_case  # noqa: E402
from runs_common import WATER_LABELS  # noqa: E402

N_BOOT = 4000


def metrics(end):
    """[(name, per-cell statistic of a list of runs, ratio?)]"""
    def rmst(key):
        return lambda rs: restricted_mean([r[key][0] for r in rs], [r[key][1] for r in rs], end)

    def median(key, log=False):
        def stat(rs):
            v = [r[key] for r in rs if r["ok"] and np.isfinite(r[key]) and (r[key] > 0 or not log)]
            if not v:
                return float("nan")
            return float(np.log(np.median(v))) if log else float(np.median(v))
        return stat
    return [("settle time 1 % (restricted mean, s)", rmst("relative"), False),
            ("settle time 1e-3 J/m (restricted mean, s)", rmst("absolute"), False),
            ("peak soil energy (ratio of medians)", median("peak_kinetic_energy", True), True),
            ("centroid travel (m, median)", median("centroid_travel_m"), False),
            ("roughness (median)", median("roughness"), False),
            ("wall time per run (ratio of medians)", median("wall_time_s", True), True)]


def contrast(terms, stat, rng):
    """terms: [(coefficient, runs)]. (value, low, high) of sum c * stat(runs), bootstrap over each cell's runs."""
    value = sum(c * stat(rs) for c, rs in terms)
    boot = []
    for _ in range(N_BOOT):
        boot.append(sum(c * stat([rs[k] for k in rng.integers(0, len(rs), len(rs))]) for c, rs in terms))
    boot = np.asarray([b for b in boot if np.isfinite(b)])
    if not np.isfinite(value) or boot.size < N_BOOT // 2:
        return float("nan"), float("nan"), float("nan")
    return float(value), float(np.percentile(boot, 2.5)), float(np.percentile(boot, 97.5))


def effects(cells):
    """[(effect name, [(coefficient, cell name)])] that the cells present allow."""
    have = {name for name, _, rs in cells if any(r["ok"] for r in rs)}
    info = {name: c for name, c, _ in cells}

    def find(soil, water, density=""):
        names = [n for n in have if info[n].get("soil_model") == soil and info[n].get("water_model") == water and
                 info[n].get("group_density", "") == density]
        return names[0] if names else None
    waters = [w for w in WATER_LABELS if any(info[n].get("water_model") == w for n in have)]
    densities = ["mass_matched", "buoyancy_matched"]
    out = []
    for d in densities:
        for w in waters:
            g, h = find("grains", "emps" if w == "seed" else w), find("groups", w, d)
            if g and h:
                out.append(("soil: groups vs grains, %s, %s" % (WATER_LABELS[w], d.replace("_", " ")), [(1, h), (-1, g)]))
    for w in waters:
        if w == "emps":
            continue
        for soil, d in [("grains", "")] + [("groups", x) for x in densities]:
            a, b = find(soil, w, d), find(soil, "emps", d)
            if a and b:
                out.append(("water: %s vs EMPS water, %s%s" % (WATER_LABELS[w], soil, ", " + d.replace("_", " ")
                                                             if d else ""), [(1, a), (-1, b)]))
    for w in waters:
        a, b = find("groups", w, "buoyancy_matched"), find("groups", w, "mass_matched")
        if a and b:
            out.append(("density: buoyancy vs mass matched, groups, %s" % WATER_LABELS[w], [(1, a), (-1, b)]))
    for w in waters:
        if w in ("emps", "seed"):
            continue
        terms = [find("groups", w, "mass_matched"), find("grains", w), find("groups", "emps", "mass_matched"),
                 find("grains", "emps")]
        if all(terms):
            out.append(("soil x water: soil effect in %s against in EMPS water" % WATER_LABELS[w],
                        list(zip((1, -1, -1, 1), terms))))
    for w in waters:
        if w == "emps":
            continue
        terms = [find("groups", w, "buoyancy_matched"), find("groups", w, "mass_matched"),
                 find("groups", "emps", "buoyancy_matched"), find("groups", "emps", "mass_matched")]
        if all(terms):
            out.append(("density x water: density effect in %s against in EMPS water" % WATER_LABELS[w],
                        list(zip((1, -1, -1, 1), terms))))
    return out


def main():
    runs_dir, case, cells, out = open_case("factorial")
    runs = {name: rs for name, _, rs in cells}
    rng = np.random.default_rng(RNG_SEED)
    lines = header(case, cells, "Toyota & Kobayashi's comparison: which factor moves each metric")
    dead = [name for name, _, rs in cells if not any(r["ok"] for r in rs)]
    if dead:
        lines += ["", "Cells with no completed run, left out of the effects: %s." % ", ".join(
            "%s (%d of %d failed)" % (n, len(runs[n]), len(runs[n])) for n in dead)]
    listed = effects(cells)
    if not listed:
        lines += ["", "No two cells of this case differ in one factor: no effect to estimate."]
    for metric, stat, ratio in metrics(case_end(runs_dir)):
        lines += ["", "## %s" % metric, "", "| effect | %s | 95 %% interval | p |" % ("ratio" if ratio else "difference"),
                  "|---|---|---|---|"]
        ranked = []
        for name, terms in listed:
            value, low, high = contrast([(c, runs[n]) for c, n in terms], stat, rng)
            p = float("nan")
            if len(terms) == 2:
                p = compare(runs[terms[0][1]], runs[terms[1][1]], lambda x, y: stat(x) - stat(y), n=2000)[3]
            show = (lambda x: fmt(np.exp(x))) if ratio else fmt
            lines.append("| %s | %s | [%s, %s] | %s |" % (name, show(value), show(low), show(high), fmt(p, 2)))
            if np.isfinite(value) and (low > 0 or high < 0):
                ranked.append((abs(value), name))
        lines += ["", "Largest effect whose interval excludes no effect: %s." % (
            max(ranked)[1] if ranked else "none")]
    (out / "factorial.md").write_text("\n".join(lines) + "\n")
    print("wrote %s" % (out / "factorial.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
