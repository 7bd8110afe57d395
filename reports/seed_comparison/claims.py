#!/usr/bin/python3
# Fed by experiments/seed_comparison/run: reads the run folders of one case and writes claims.md and kaplan_meier.png:
# Toyota & Kobayashi's three claims, each as an effect between the grains and the groups of one pair of cells, with a
# 95 % bootstrap interval and a permutation-test p-value (ensemble_statistics.py), and per cell the settle times with
# censoring. The pairs: the seed's (grains in EMPS water against groups in classic water), the same-water pair (both
# in EMPS water), and in every water model the grains against the groups of each density.
#   1. Groups settle sooner: the restricted mean settle time (area under the Kaplan-Meier curve of the fraction of
#      runs still moving, to the end time), groups minus grains; negative supports the claim. Thresholds: 1 % of the
#      run's own peak, and 1e-3 J/m for every cell. A run still moving at its end, or failed, is censored there.
#   2. Grains move more smoothly: roughness = rms(E - E_0.1s) / max(E_0.1s) over the run, E the soil kinetic energy
#      and E_0.1s its 0.1 s centred mean; grains minus groups of the medians; negative supports the claim.
#   3. Grains are cheaper per run: the ratio of the median wall times, grains / groups; below 1 supports the claim.
# Roughness and cost use the completed runs; failed runs are counted in every table.
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ensemble_statistics import (ABSOLUTE_THRESHOLD, HOLD, compare, kaplan_meier, km_median,  # noqa: E402
                                 median_iqr, restricted_mean)
from run_figures import case_end, fmt, header, open_case  # noqa: E402
from runs_common import WATER_LABELS, cell_label  # noqa: E402

THRESHOLDS = (("relative", "1 % of peak"), ("absolute", "%g J/m" % ABSOLUTE_THRESHOLD))
CLAIM_NAMES = ["groups settle sooner (%s): restricted mean, groups - grains (s)" % label for _, label in THRESHOLDS] + [
    "grains move more smoothly: roughness, grains - groups", "grains are cheaper per run: wall time, grains / groups"]


def pairs(case, cells):
    """[(title, grains cell, groups cell)]: the seed's pair, the same-water pair, then every groups cell against
    the grains in the same water (the seed's water of the grains is EMPS water)."""
    by_name = {name: cell for name, cell, _ in cells}
    out = []
    for title, key in (("the seed's pair", "seed_pair"), ("the same-water pair", "same_water_pair")):
        pair = case.get(key, [])
        if len(pair) == 2 and all(p in by_name for p in pair):
            out.append((title, pair[0], pair[1]))
    seen = {(g, h) for _, g, h in out}
    for name, cell in by_name.items():
        if cell.get("soil_model") != "groups":
            continue
        water = cell["water_model"]
        grains = [n for n, c in by_name.items() if c.get("soil_model") == "grains" and
                  c.get("water_model") == ("emps" if water == "seed" else water)]
        if grains and (grains[0], name) not in seen:
            out.append(("%s, %s" % (WATER_LABELS.get(water, water), cell["group_density"].replace("_", " ")),
                        grains[0], name))
    return out


def claim_results(case, cells, end):
    """[(title, grains, groups, [(claim, effect, low, high, p, verdict)])]."""
    runs = {name: rs for name, _, rs in cells}

    def rmst_difference(x, y):  # x: groups, y: grains; items (time, settled)
        return (restricted_mean([u[0] for u in x], [u[1] for u in x], end) -
                restricted_mean([u[0] for u in y], [u[1] for u in y], end))

    def median_difference(x, y):
        return float(np.median(x) - np.median(y))

    def log_ratio(x, y):
        return float(np.log(np.median(x) / np.median(y)))

    results = []
    for title, g_name, h_name in pairs(case, cells):
        grains, groups = runs[g_name], runs[h_name]
        dead = [n for n, rs in ((g_name, grains), (h_name, groups)) if not any(r["ok"] for r in rs)]
        if dead:
            nan = float("nan")
            note = "not measured: every run of %s failed" % " and ".join(dead)
            results.append((title, g_name, h_name, [(c, nan, nan, nan, nan, note) for c in CLAIM_NAMES]))
            continue
        rows = []
        for key, label in THRESHOLDS:
            e, lo, hi, p = compare([r[key] for r in groups], [r[key] for r in grains], rmst_difference)
            rows.append((CLAIM_NAMES[len(rows)], e, lo, hi, p, verdict(e, lo, hi, p)))
        x = [r["roughness"] for r in grains if np.isfinite(r["roughness"])]
        y = [r["roughness"] for r in groups if np.isfinite(r["roughness"])]
        e, lo, hi, p = compare(x, y, median_difference)
        rows.append((CLAIM_NAMES[2], e, lo, hi, p, verdict(e, lo, hi, p)))
        x = [r["wall_time_s"] for r in grains if r["ok"]]
        y = [r["wall_time_s"] for r in groups if r["ok"]]
        e, lo, hi, p = compare(x, y, log_ratio)
        rows.append((CLAIM_NAMES[3], np.exp(e), np.exp(lo), np.exp(hi), p, verdict(e, lo, hi, p)))
        results.append((title, g_name, h_name, rows))
    return results


def verdict(effect, low, high, p):
    """Every claim says its effect is negative (log ratio for the cost)."""
    if not all(np.isfinite([effect, low, high, p])):
        return "not measured"
    if p < 0.05 and high < 0:
        return "supported"
    if p < 0.05 and low > 0:
        return "contradicted"
    return "not resolved"


def main():
    runs_dir, case, cells, out = open_case("claims")
    end = case_end(runs_dir)
    lines = header(case, cells, "Toyota & Kobayashi's claims, measured") + [
        "", "Settle time: the first time after which the soil kinetic energy, smoothed over 0.1 s, stays at or below "
        "the threshold to the end, counted only if it stays there %.1f s; otherwise the run is censored at its end "
        "(failed runs at their failure). Thresholds: 1 %% of the run's own peak (relative), and %g J/m (absolute). "
        "The Kaplan-Meier median and the restricted mean (to %g s) count the censored runs." % (
            HOLD, ABSOLUTE_THRESHOLD, end), "",
        "| cell | runs | failed | energy at release, max (J/m) | settled rel. / abs. | KM median rel. / abs. (s) | "
        "restricted mean rel. / abs. (s) | roughness, median (IQR) |", "|---|---|---|---|---|---|---|---|"]
    for name, cell, rs in cells:
        times = {k: ([r[k][0] for r in rs], [r[k][1] for r in rs]) for k, _ in THRESHOLDS}
        km = [km_median(*times[k]) for k, _ in THRESHOLDS]
        rm, r1, r3 = median_iqr([r["roughness"] for r in rs])
        lines.append("| %s | %d | %d | %s | %d / %d | %s / %s | %s / %s | %s (%s-%s) |" % (
            cell_label(name, cell), len(rs), sum(not r["ok"] for r in rs),
            fmt(max(r["release_kinetic_energy"] for r in rs)), sum(times["relative"][1]),
            sum(times["absolute"][1]), *("not reached" if np.isinf(x) else fmt(x) for x in km),
            fmt(restricted_mean(*times["relative"], end)), fmt(restricted_mean(*times["absolute"], end)),
            fmt(rm), fmt(r1), fmt(r3)))
    results = claim_results(case, cells, end)
    if not results:
        lines += ["", "This case has no pair of a grains cell and a groups cell in the same design: no claim to test."]
    for title, g_name, h_name, rows in results:
        lines += ["", "## %s: %s against %s" % (title[0].upper() + title[1:], g_name, h_name), "",
                  "| claim | effect | 95 % interval | p | verdict |", "|---|---|---|---|---|"]
        lines += ["| %s | %s | [%s, %s] | %s | %s |" % (c, fmt(e), fmt(lo), fmt(hi), fmt(p, 2), v)
                  for c, e, lo, hi, p, v in rows]
    lines += ["", "A claim is supported when its whole 95 % bootstrap interval lies on the claim's side of no effect and "
              "the permutation-test p (10,000 relabellings) is below 0.05, contradicted when both say the opposite, and "
              "otherwise not resolved at this N. Wall times are from the runs' own sitting (two runs at a time on two "
              "cores, one thread each).", "", "Figure: kaplan_meier.png (the fraction of runs still moving)."]
    (out / "claims.md").write_text("\n".join(lines) + "\n")
    plot(cells, end, out / "kaplan_meier.png")
    print("wrote %s" % (out / "claims.md"))
    return 0


def plot(cells, end, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    waters = [w for w in WATER_LABELS if any(c.get("water_model") == w for _, c, _ in cells)] or [""]
    fig, axes = plt.subplots(2, len(waters), figsize=(3.6 * len(waters) + 1, 6.5), sharey=True, squeeze=False)
    for col, water in enumerate(waters):
        for row, (key, title) in enumerate(THRESHOLDS):
            ax = axes[row][col]
            for name, cell, rs in cells:
                if cell.get("water_model", "") != water and not (water == "seed" and name == "grains_emps"):
                    continue
                times = [r[key][0] for r in rs]
                t, s = kaplan_meier(times, [r[key][1] for r in rs])
                last = max(times)  # the curve ends with the last run observed (a failed run leaves early)
                ax.step(np.append(t[t <= last], last), np.append(s[t <= last], s[t <= last][-1]), where="post",
                        label="%s (N = %d, %d failed)" % (cell_label(name, cell), len(rs),
                                                          sum(not r["ok"] for r in rs)))
            ax.set_title("%s; threshold %s" % (WATER_LABELS.get(water, water or "cells"), title), fontsize=8)
            ax.set_xlim(0, end)
            ax.grid(alpha=0.3)
            if row == 1:
                ax.set_xlabel("t (s)")
            if row == 0:
                ax.legend(fontsize=6)
    for row in range(2):
        axes[row][0].set_ylabel("fraction still moving (Kaplan-Meier)")
    fig.tight_layout()
    fig.savefig(path, dpi=130)


if __name__ == "__main__":
    sys.exit(main())
