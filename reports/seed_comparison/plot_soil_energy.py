#!/usr/bin/python3
# Fed by experiments/seed_comparison/run (the seed comparison): reads <runs>/<cell>/seed_<k>/timeseries.csv and
# summary.json and draws soil_energy.png, one panel per water model: the soil kinetic energy (translation + rotation)
# against time, smoothed over 0.1 s (centred, the rule of the settle time), every run of every cell (thin; dotted
# when it failed) and the cell's median with its interquartile band over the runs that reached each time (thick);
# log scale. The grains' EMPS-water cell is drawn in the seed-water panel too (it is the seed's grains cell).
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from runs_common import WATER_LABELS, case_cells, cell_label, cell_runs, moving_average, summary, timeseries  # noqa

COLORS = {("grains", ""): "#c8641e", ("groups", "mass_matched"): "#1f5fbf",
          ("groups", "buoyancy_matched"): "#2a9d4a"}


def draw_cell(ax, case_dir, name, cell):
    color = COLORS.get((cell.get("soil_model"), cell.get("group_density", "")), "#7f7f7f")
    curves = []
    for folder in cell_runs(case_dir, name):
        ts = timeseries(folder)
        if "t" not in ts or len(ts["t"]) < 2:
            continue
        t, smooth = ts["t"], moving_average(ts["t"], ts["soil_kinetic_energy"], 0.1)
        ok = summary(folder).get("status") == "completed"
        ax.plot(t, np.maximum(smooth, 1e-12), color=color, lw=0.4, alpha=0.35, ls="-" if ok else ":")
        curves.append((t, smooth))
    if not curves:
        return
    # Median and interquartile band over the runs that reached each time (a failed run leaves the ensemble at its
    # failure; the label gives the count at the end).
    grid = max((c[0] for c in curves), key=len)
    values = np.full((len(curves), len(grid)), np.nan)
    for k, (t, smooth) in enumerate(curves):
        values[k, :len(t)] = smooth[:len(grid)]
    with np.errstate(all="ignore"):
        median = np.nanmedian(values, axis=0)
        q1, q3 = np.nanpercentile(values, 25, axis=0), np.nanpercentile(values, 75, axis=0)
    ax.fill_between(grid, np.maximum(q1, 1e-12), np.maximum(q3, 1e-12), color=color, alpha=0.15, lw=0)
    reached = int(np.count_nonzero(np.isfinite(values[:, -1])))
    ax.plot(grid, np.maximum(median, 1e-12), color=color, lw=1.8,
            label="%s (N = %d, %d at the end)" % (cell_label(name, cell), len(curves), reached))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    cells = case_cells(a.runs)
    if not cells:
        print("plot_soil_energy: no runs in %s" % a.runs, file=sys.stderr)
        return 1
    waters = [w for w in WATER_LABELS if any(c.get("water_model") == w for _, c in cells)] or [""]
    fig, axes = plt.subplots(len(waters), 1, figsize=(8, 3.2 * len(waters) + 0.5), sharex=True, squeeze=False)
    for ax, water in zip(axes[:, 0], waters):
        for name, cell in cells:
            if cell.get("water_model", "") == water or (water == "seed" and name == "grains_emps"):
                draw_cell(ax, a.runs, name, cell)
        ax.set_yscale("log")
        ax.set_ylim(1e-7, None)
        ax.set_ylabel("soil KE (J/m), 0.1 s mean")
        ax.set_title(WATER_LABELS.get(water, "all cells"), fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    axes[-1][0].set_xlabel("t (s), water released at 0")
    fig.suptitle("Soil kinetic energy (thick: median, band: IQR; thin: runs, dotted: failed runs)", fontsize=9)
    fig.tight_layout()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "soil_energy.png", dpi=140)
    print("wrote %s" % (out / "soil_energy.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
