#!/usr/bin/python3
"""Hydrostatic tank: how the spurious motion grows, one markdown row per run (kinetic energy at fixed times).

Fed by experiments/hydrostatic (run folders of hydrostatic.toml: the constraints sweep and diagnostic runs with one
setting changed). Reads only run folders: timeseries.csv (t, fluid_kinetic_energy, p_<probe>), summary.json
(status, reason) and the folder's name (a sweep's `key=value,...`). Columns: the fluid kinetic energy (J/m) at a
few times, the e-folding time of its growth between 0.05 and 0.15 s, the first time the probe's standard deviation
over a 0.1 s window exceeds 5 % of the expected pressure, and the run's status.

    reports/hydrostatic/noise_growth.py RUN_FOLDER... [--out reports/hydrostatic/noise_growth.md]
"""
import argparse
import csv
import json
import math
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TIMES = [0.05, 0.1, 0.2, 0.4, 0.8]


def value_at(t, y, at):
    return float(np.interp(at, t, y)) if t[0] <= at <= t[-1] else math.nan


def row_of(folder):
    summary = json.load(open(os.path.join(folder, "summary.json")))
    with open(os.path.join(folder, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    probe = [k for k in rows[0] if k.startswith("p_")][0]
    t = np.array([float(r["t"]) for r in rows])
    ke = np.array([float(r["fluid_kinetic_energy"]) for r in rows])
    p = np.array([float(r[probe]) for r in rows])
    expected = summary.get("validation", {}).get("hydrostatic_expected_pa", math.nan)
    k0, k1 = value_at(t, ke, 0.05), value_at(t, ke, 0.15)
    efold = 0.1 / math.log(k1 / k0) if k0 > 0 and k1 > k0 else math.nan
    step = np.median(np.diff(t))
    n = max(2, int(round(0.1 / step)))
    onset = next((t[i] for i in range(n, len(t)) if t[i] > 0.1 and np.std(p[i - n:i]) > 0.05 * expected), math.nan)
    status = summary.get("status", "?")
    if status != "completed":
        status += " at t = %.3g s" % summary.get("simulated_time", math.nan)
    return ([os.path.basename(os.path.normpath(folder)).replace(",", ", ")] +
            ["%.2g" % value_at(t, ke, x) for x in TIMES] + ["%.3g" % efold, "%.3g" % onset, status])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", default=os.path.join(HERE, "noise_growth.md"))
    args = parser.parse_args()
    lines = ["# Hydrostatic tank: growth of the spurious motion", "",
             "Fluid kinetic energy in J/m (the water has 40 kg/m); e-folding time of its growth over 0.05-0.15 s;"
             " onset: first time after 0.1 s the probe's std over 0.1 s exceeds 5 % of rho g (H_eff - y).", "",
             "| run | " + " | ".join("KE at %g s" % x for x in TIMES) + " | e-folding (s) | onset (s) | status |",
             "|" + "---|" * (len(TIMES) + 4)]
    for folder in args.runs:
        if os.path.exists(os.path.join(folder, "summary.json")):
            lines.append("| " + " | ".join(row_of(folder)) + " |")
    open(args.out, "w").write("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
