#!/usr/bin/python3
# Fed by experiments/seed_comparison/run (the seed comparison): reads <runs>/<model>/seed_<k>/timeseries.csv
# and summary.json and draws soil_energy.png: the soil kinetic energy (translation + rotation) against time, smoothed
# over 0.1 s (centred, the rule of the settle time), every run of every model (thin) and the ensemble median with
# its interquartile band over the runs that reached each time (thick), with the 1 % settle times marked; log scale. A lower panel shows the raw (unsmoothed) energy at the output interval,
# so that a run that failed early is not read through the smoothing window.
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from runs_common import LABELS, MODELS, model_runs, moving_average, summary, timeseries  # noqa: E402

COLORS = {"non_uniform": "#c8641e", "uniform_group": "#1f5fbf", "uniform_group_buoyancy_matched": "#2a9d4a",
          "uniform_group_emps": "#17a2b8",
          "size_ratio_10": "#8e44ad", "size_ratio_20": "#7f6000"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    fig, (ax, raw) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    drawn = 0
    for model in MODELS:
        curves = []
        for folder in model_runs(a.runs, model):
            ts = timeseries(folder)
            if "t" not in ts or len(ts["t"]) < 2:
                continue
            t, e = ts["t"], ts["soil_kinetic_energy"]
            smooth = moving_average(t, e, 0.1)
            ok = summary(folder).get("status") == "completed"
            ax.plot(t, np.maximum(smooth, 1e-12), color=COLORS[model], lw=0.6, alpha=0.45,
                    ls="-" if ok else ":")
            raw.plot(t, np.maximum(e, 1e-12), color=COLORS[model], lw=0.7, alpha=0.7, ls="-" if ok else ":")
            curves.append((t, smooth))
            soil = summary(folder).get("soil", {})
            if ok and soil.get("settled"):
                ax.axvline(soil["settle_time_s"], color=COLORS[model], lw=0.5, ls="--", alpha=0.5)
        if not curves:
            continue
        # Median and interquartile band over the runs that reached each time (a failed run leaves the ensemble
        # at its failure; the label gives the count at the end).
        grid = max((c[0] for c in curves), key=len)
        values = np.full((len(curves), len(grid)), np.nan)
        for k, (t, smooth) in enumerate(curves):
            values[k, :len(t)] = smooth[:len(grid)]
        median = np.nanmedian(values, axis=0)
        q1, q3 = np.nanpercentile(values, 25, axis=0), np.nanpercentile(values, 75, axis=0)
        ax.fill_between(grid, np.maximum(q1, 1e-12), np.maximum(q3, 1e-12), color=COLORS[model], alpha=0.15, lw=0)
        reached = int(np.count_nonzero(np.isfinite(values[:, -1])))
        ax.plot(grid, np.maximum(median, 1e-12), color=COLORS[model], lw=1.8,
                label="%s (N = %d, %d at the end)" % (LABELS[model], len(curves), reached))
        drawn += 1
    if not drawn:
        print("plot_soil_energy: no runs in %s" % a.runs, file=sys.stderr)
        return 1
    ax.set_yscale("log")
    raw.set_yscale("log")
    raw.set_xlabel("t (s), water released at 0")
    raw.set_ylabel("raw soil kinetic energy (J/m)")
    raw.grid(alpha=0.3, which="both")
    ax.set_ylabel("soil kinetic energy (J per m depth), 0.1 s mean")
    ax.set_title("Soil kinetic energy (thick: median, band: IQR; thin: runs, dotted: failed runs, dashed: 1 % settle "
                 "times)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "soil_energy.png", dpi=150)
    print("wrote %s" % (out / "soil_energy.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
