#!/usr/bin/python3
"""Hydrostatic tank: probe pressure against time, several runs on one plot, with rho g (H_eff - y).

Fed by experiments/hydrostatic (run folders of hydrostatic.toml). Reads only run folders: timeseries.csv
(t, p_<probe>) and summary.json (validation.hydrostatic_expected_pa, policies).

    reports/hydrostatic/plot_pressure.py RUN_FOLDER... [--out reports/hydrostatic/pressure.png]
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", default=os.path.join(HERE, "pressure.png"))
    args = parser.parse_args()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    expected = None
    for folder in args.runs:
        summary = json.load(open(os.path.join(folder, "summary.json")))
        v = summary.get("validation", {})
        expected = v.get("hydrostatic_expected_pa", expected)
        with open(os.path.join(folder, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        probe = [k for k in rows[0] if k.startswith("p_")][0]
        t = [float(r["t"]) for r in rows]
        p = [float(r[probe]) for r in rows]
        label = (f"{summary['policies']['constraint']}: mean {100 * v.get('hydrostatic_mean_rel_error', float('nan')):+.1f} %,"
                 f" std {100 * v.get('hydrostatic_std_rel', float('nan')):.1f} %")
        ax.plot(t, p, lw=0.7, label=label)
    if expected:
        ax.axhline(expected, color="k", ls="--", label="rho g (H_eff - y)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("probe pressure (Pa)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    print(args.out)


if __name__ == "__main__":
    main()
