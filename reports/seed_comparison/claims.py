#!/usr/bin/python3
# Fed by experiments/seed_comparison/run: reads <runs>/<model>/seed_<k>/ (summary.json, timeseries.csv) of one case and
# writes claims.md and kaplan_meier.png: Toyota & Kobayashi's three claims, each as an effect size between the grains
# (non_uniform) and each group model, with a 95 % bootstrap interval and a permutation-test p-value
# (ensemble_statistics.py), and per model the settle times with censoring.
#   1. Groups settle sooner: the restricted mean settle time (area under the Kaplan-Meier curve of the fraction of
#      runs still moving, to the end time), groups minus grains; negative supports the claim. Thresholds: 1 % of the
#      run's own peak, and 1e-3 J/m for every model. A run still moving at its end, or failed, is censored there.
#   2. Grains move more smoothly: roughness = rms(E - E_0.1s) / max(E_0.1s) over the run, E the soil kinetic energy
#      and E_0.1s its 0.1 s centred mean; grains minus groups of the medians; negative supports the claim.
#   3. Grains are cheaper per run: the ratio of the median wall times, grains / groups; below 1 supports the claim.
# Roughness and cost use the completed runs; failed runs are counted in every table.
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ensemble_statistics import (ABSOLUTE_THRESHOLD, HOLD, compare, kaplan_meier, km_median,  # noqa: E402
                                 median_iqr, restricted_mean, settle)
from runs_common import LABELS, MODELS, case_description, model_runs, moving_average, summary, timeseries  # noqa

GRAINS = "non_uniform"
GROUPS = ["uniform_group", "uniform_group_buoyancy_matched", "uniform_group_emps"]


def run_figures(folder, end):
    s = summary(folder)
    ts = timeseries(folder)
    t, e = ts.get("t", np.array([])), ts.get("soil_kinetic_energy", np.array([]))
    ok = s.get("status") == "completed"
    rel, abs_ = settle(t, e, relative=0.01), settle(t, e, absolute=ABSOLUTE_THRESHOLD)
    rough = float("nan")
    if ok and len(t) > 2:
        smooth = moving_average(t, e, 0.1)
        rough = float(np.sqrt(np.mean((e - smooth) ** 2)) / smooth.max()) if smooth.max() > 0 else 0.0
    return {"ok": ok, "relative": rel, "absolute": abs_, "roughness": rough,
            "wall": s.get("wall_time_s", float("nan")) if ok else float("nan"),
            "release": float(e[0]) if len(e) else float("nan"),
            "build": s.get("build", {}).get("git_revision", "")}


def fmt(x, digits=3):
    return "-" if x is None or not np.isfinite(x) else "%.*g" % (digits, x)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    case = case_description(a.runs)
    end = float(case.get("end_s", 5.0))
    runs = {m: [run_figures(f, end) for f in model_runs(a.runs, m)] for m in MODELS}
    runs = {m: r for m, r in runs.items() if r}
    if not runs:
        print("claims: no runs in %s" % a.runs, file=sys.stderr)
        return 1
    lines = ["# Toyota & Kobayashi's claims, measured", "",
             "Case `%s`, command `%s`. Builds of the runs: %s." % (
                 case.get("case", "?"), case.get("command", "?"),
                 ", ".join(sorted({r["build"] for rs in runs.values() for r in rs}))), "",
             "Settle time: the first time after which the soil kinetic energy, smoothed over 0.1 s, stays at or below the "
             "threshold to the end, counted only if it stays there %.1f s; otherwise the run is censored at its end "
             "(failed runs at their failure). Thresholds: 1 %% of the run's own peak (relative), and %g J/m "
             "(absolute). Medians are over the runs that settled; the Kaplan-Meier median and the restricted mean "
             "(to %g s) count the censored ones." % (HOLD, ABSOLUTE_THRESHOLD, end), "",
             "| model | runs | failed | energy at release, median (max), J/m | settled rel. / abs. | settle time rel., "
             "median (IQR) s | KM median rel. / abs. s | restricted mean rel. / abs. s | roughness, median (IQR) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for m, rs in runs.items():
        times = {k: ([r[k][0] for r in rs], [r[k][1] for r in rs]) for k in ("relative", "absolute")}
        med, q1, q3 = median_iqr([r["relative"][0] for r in rs if r["relative"][1]])
        rm, r1, r3 = median_iqr([r["roughness"] for r in rs])
        rel_med, abs_med = (km_median(*times[k]) for k in ("relative", "absolute"))
        lines.append("| %s | %d | %d | %s (%s) | %d / %d | %s (%s-%s) | %s / %s | %s / %s | %s (%s-%s) |" % (
            LABELS[m], len(rs), sum(not r["ok"] for r in rs), fmt(np.median([r["release"] for r in rs])),
            fmt(max(r["release"] for r in rs)), sum(times["relative"][1]), sum(times["absolute"][1]),
            fmt(med), fmt(q1), fmt(q3), fmt(rel_med) if np.isfinite(rel_med) else "not reached",
            fmt(abs_med) if np.isfinite(abs_med) else "not reached",
            fmt(restricted_mean(*times["relative"], end)), fmt(restricted_mean(*times["absolute"], end)),
            fmt(rm), fmt(r1), fmt(r3)))

    if GRAINS not in runs:
        lines += ["", "The claims compare the grains (%s) with the groups; this case has no grains." % GRAINS]
    else:
        lines += claim_lines(runs, end)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "claims.md").write_text("\n".join(lines) + "\n")
    plot(runs, end, out / "kaplan_meier.png")
    print("wrote %s" % (out / "claims.md"))
    return 0


def claim_lines(runs, end):
    def rmst_difference(key):
        def stat(x, y):  # x: groups, y: grains; items are (time, settled)
            return (restricted_mean([u[0] for u in x], [u[1] for u in x], end) -
                    restricted_mean([u[0] for u in y], [u[1] for u in y], end))
        return stat

    def median_difference(x, y):
        return float(np.median(x) - np.median(y))

    def log_ratio(x, y):
        return float(np.log(np.median(x) / np.median(y)))

    lines = ["", "## The claims, grains against each group model", "",
              "Effect, 95 % bootstrap interval [low, high], and the permutation-test p-value (10,000 relabellings).",
              "", "| claim | pair | effect | interval | p | supports the claim? |", "|---|---|---|---|---|---|"]
    grains = runs[GRAINS]
    for g in [m for m in GROUPS if m in runs]:
        groups = runs[g]
        pair = "grains vs %s" % LABELS[g]
        for key, label in (("relative", "1 % of peak"), ("absolute", "%g J/m" % ABSOLUTE_THRESHOLD)):
            e, lo, hi, p = compare([r[key] for r in groups], [r[key] for r in grains], rmst_difference(key))
            lines.append("| groups settle sooner (%s): restricted mean, groups - grains (s) | %s | %s | [%s, %s] | %s "
                         "| %s |" % (label, pair, fmt(e), fmt(lo), fmt(hi), fmt(p, 2), verdict(e, lo, hi, p, -1)))
        x = [r["roughness"] for r in grains if np.isfinite(r["roughness"])]
        y = [r["roughness"] for r in groups if np.isfinite(r["roughness"])]
        e, lo, hi, p = compare(x, y, median_difference)
        lines.append("| grains move more smoothly: roughness, grains - groups | %s | %s | [%s, %s] | %s | %s |" % (
            pair, fmt(e), fmt(lo), fmt(hi), fmt(p, 2), verdict(e, lo, hi, p, -1)))
        x = [r["wall"] for r in grains if np.isfinite(r["wall"])]
        y = [r["wall"] for r in groups if np.isfinite(r["wall"])]
        e, lo, hi, p = compare(x, y, log_ratio)
        lines.append("| grains are cheaper per run: wall time, grains / groups | %s | %s | [%s, %s] | %s | %s |" % (
            pair, fmt(np.exp(e)), fmt(np.exp(lo)), fmt(np.exp(hi)), fmt(p, 2), verdict(e, lo, hi, p, -1)))
    lines += ["", "A claim is supported when its whole 95 % interval lies on the claim's side of no effect and p < 0.05, "
              "contradicted when it lies on the other side and p < 0.05, and otherwise not resolved at this N. Wall times are "
              "from the runs' own sitting (two runs at a time on two cores), so the cost ratio carries that noise.",
              "", "Figure: kaplan_meier.png (the fraction of runs still moving, by threshold)."]
    return lines


def verdict(effect, low, high, p, sign):
    """sign -1: the claim says the effect is negative; +1: positive."""
    if not all(np.isfinite([effect, low, high, p])):
        return "not measured"
    if p < 0.05 and (high < 0 if sign < 0 else low > 0):
        return "supported"
    if p < 0.05 and (low > 0 if sign < 0 else high < 0):
        return "contradicted"
    return "not resolved"


def plot(runs, end, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, (key, title) in zip(axes, (("relative", "1 % of the run's peak"),
                                       ("absolute", "%g J/m" % ABSOLUTE_THRESHOLD))):
        for m, rs in runs.items():
            t, s = kaplan_meier([r[key][0] for r in rs], [r[key][1] for r in rs])
            ax.step(np.append(t, end), np.append(s, s[-1]), where="post", label="%s (N = %d)" % (LABELS[m], len(rs)))
        ax.set_title("settle threshold: %s" % title, fontsize=9)
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("fraction of runs still moving (Kaplan-Meier)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)


if __name__ == "__main__":
    sys.exit(main())
