#!/usr/bin/python3
"""Dam-break convergence in l0: front speed, residual column height and volume drift against l0 per policy set.

Fed by experiments/dam_break/convergence (two sweeps over particles.l0). Reads run folders only: summary.json
(validation, status, build, wall time) and resolved.toml (l0). For each set and metric, the observed order is the
least-squares slope of log |error| against log l0 over the completed runs. Writes convergence.md and one plot per
metric, convergence_{front_speed,residual_height,volume_drift}.png.

    reports/dam_break/convergence.py NAME=SWEEP_FOLDER ... [--out-dir reports/dam_break]
"""
import argparse
import glob
import json
import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
A = 0.1  # the column width of dam_break.toml
METRICS = [  # (key in validation, file stem, label)
    ("martin_moyce_front_speed_rel_error", "front_speed", "front speed dZ/dT, 1.8 <= T <= 3.3"),
    ("martin_moyce_residual_rms_rel_error", "residual_height", "residual column height H(tau), rms"),
    ("volume_drift", "volume_drift", "volume drift, mean n/n0 - 1 at the end"),
]


def setting(folder, key):
    m = re.search(r"^%s\s*=\s*([-+0-9.eE]+)" % key, open(os.path.join(folder, "resolved.toml")).read(), re.M)
    return float(m.group(1))


def runs_of(sweep):
    out = []
    for folder in sorted(glob.glob(os.path.join(sweep, "*", "summary.json"))):
        folder = os.path.dirname(folder)
        s = json.load(open(os.path.join(folder, "summary.json")))
        out.append({"l0": setting(folder, "l0"), "dt_max": setting(folder, "dt_max"), "status": s.get("status", "?"), "v": s.get("validation", {}),
                    "build": s.get("build", {}).get("git_revision", "?"), "wall": s.get("wall_time_s"),
                    "dt_min": s.get("dt", {}).get("min") or math.nan,
                    "fluid": s.get("counts", {}).get("fluid"), "policies": s.get("policies", {})})
    return sorted(out, key=lambda r: -r["l0"])


def order(runs, key):
    pts = [(r["l0"], abs(r["v"][key])) for r in runs
           if r["status"] == "completed" and isinstance(r["v"].get(key), float) and r["v"][key] != 0]
    if len(pts) < 2:
        return math.nan
    x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(x, y, 1)[0])


def pct(x, signed=False):
    return "-" if not isinstance(x, float) or math.isnan(x) else ("%+.1f %%" if signed else "%.1f %%") % (100 * x)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sets", nargs="+", help="NAME=SWEEP_FOLDER")
    parser.add_argument("--out-dir", default=HERE)
    args = parser.parse_args()
    sets = [(s.split("=", 1)[0], runs_of(s.split("=", 1)[1])) for s in args.sets]
    builds = sorted({r["build"] for _, runs in sets for r in runs})
    lines = ["# Dam break, convergence in l0", "",
             "Martin & Moyce (1952), n^2 = 2, a = 0.1 m, to T = 4.2 (0.3 s), Courant 0.2, dt_max as listed (dam_break.toml otherwise);"
             " build %s; `experiments/dam_break/convergence` (one thread a run). Front speed (dZ/dT"
             " fitted by least squares over 1.8 <= T <= 3.3) relative to the same fit of the data (1.371), signed; residual"
             " column height H = eta/(n^2 a) against tau = t sqrt(g/a), rms of the relative error on Table 6's"
             " 0.56 <= tau <= 2.45, no shift; volume drift: mean n/n0 - 1 over interior fluid at the end, signed. Order: the"
             " least-squares slope of log |error| against log l0 (positive: the error falls as l0 falls; with the"
             " sign of an error changing between resolutions it is not an order of accuracy)." % ", ".join(builds), ""]
    for name, runs in sets:
        p = runs[0]["policies"] if runs else {}
        lines += ["## %s: constraint %s, gradient %s, Laplacian %s, surface pressure %s, free surface %s" % (
            name, p.get("constraint"), p.get("gradient"), p.get("laplacian"), p.get("surface_pressure"),
            p.get("free_surface")), "",
            "| l0 | dt_max (s) | fluid particles | front speed error | residual height error | volume drift | shifted front error"
            " (best dT) | unshifted front error | smallest dt (s) | wall time (s) | build | status |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in runs:
            v = r["v"]
            lines.append("| a/%d | %.3g | %s | %s | %s | %s | %s (%s) | %s | %.2g | %s | %s | %s |" % (
                round(A / r["l0"]), r["dt_max"], r["fluid"], pct(v.get("martin_moyce_front_speed_rel_error"), True),
                pct(v.get("martin_moyce_residual_rms_rel_error")), pct(v.get("volume_drift"), True),
                pct(v.get("martin_moyce_shifted_rms_rel_error")), "%.3f" % v.get("martin_moyce_best_shift", math.nan),
                pct(v.get("martin_moyce_rms_rel_error")), r["dt_min"], "%.0f" % r["wall"] if r["wall"] else "-",
                r["build"][:7] + ("-dirty" if r["build"].endswith("dirty") else ""), r["status"]))
        lines.append("| order | | | %s | | | | | | |" % " | ".join("%.2f" % order(runs, k) for k, _, _ in METRICS))
        lines.append("")
    os.makedirs(args.out_dir, exist_ok=True)
    open(os.path.join(args.out_dir, "convergence.md"), "w").write("\n".join(lines))
    for key, stem, label in METRICS:
        fig, ax = plt.subplots(figsize=(5, 4))
        for name, runs in sets:
            done = [r for r in runs if r["status"] == "completed" and isinstance(r["v"].get(key), float)]
            ax.loglog([r["l0"] for r in done], [abs(r["v"][key]) for r in done], "o-",
                      label="%s (order %.2f)" % (name, order(runs, key)))
        if key != "volume_drift":
            ax.axhline(0.05, color="grey", ls=":", label="target 5 %")
        ax.set_xlabel("l0 (m)")
        ax.set_ylabel("|error|")
        ax.set_title(label, fontsize=9)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(args.out_dir, "convergence_%s.png" % stem), dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main()
