#!/usr/bin/python3
# Fed by experiments/seed_comparison/run (the seed comparison; Toyota & Kobayashi's Fig. 1): reads the VTK snapshots
# listed in <runs>/<cell>/seed_1/snapshot.pvd and draws, in the seed's layout (one row per cell x one column per
# time: 0.00, 0.57, 1.80 s), snapshots_seed_pair.png (the seed's two cells) and snapshots_same_water.png (both soil
# models in EMPS water); a case without those pairs gets snapshots.png of all its cells. Water as points, soil grains
# as circles of their true diameter (a group as its members, coloured by group), walls in grey; dummy particles left
# out. A time the run did not reach is marked as missing.
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from runs_common import case_cells, case_description, cell_label, cell_runs, read_vtu, snapshots, summary  # noqa

TIMES = [0.0, 0.57, 1.8]


def circles(ax, xy, d, colors, **kw):
    ax.add_collection(EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=xy, offset_transform=ax.transData,
                                        facecolors=colors, **kw))


def draw(ax, vtu):
    a = read_vtu(vtu)
    kind = a["kind"].astype(int)
    xy = a["position"][:, :2]
    d = a["diameter"]
    fluid, soil, wall = kind == 0, kind == 1, kind == 2
    ax.scatter(xy[fluid, 0], xy[fluid, 1], s=0.6, c="#3b7dd8", linewidths=0, rasterized=True)
    circles(ax, xy[wall], d[wall], "#9a9a9a", edgecolors="none")
    if soil.any():
        grp = a.get("group", np.full(len(kind), -1.0))[soil]
        cmap = plt.get_cmap("tab20")
        if (grp >= 0).any():
            colors = [cmap(int(k) % 20) for k in grp]
            circles(ax, xy[soil], d[soil], colors, edgecolors="#5a3a1a", linewidths=0.15)
        else:
            circles(ax, xy[soil], d[soil], "#c8964b", edgecolors="#5a3a1a", linewidths=0.4)


def panel(case_dir, cells, path, title):
    fig, axes = plt.subplots(len(cells), len(TIMES), figsize=(11, 2.6 * len(cells) + 0.4), squeeze=False)
    for row, (name, cell) in enumerate(cells):
        folder = cell_runs(case_dir, name)[0]
        status = summary(folder).get("status", "")
        snaps = snapshots(folder)
        shown_last = False
        for col, t in enumerate(TIMES):
            ax = axes[row][col]
            ax.set_aspect("equal")
            ax.set_xlim(-0.02, 0.62)
            ax.set_ylim(-0.02, 0.42)
            ax.set_xticks([0, 0.2, 0.4, 0.6])
            ax.set_yticks([0, 0.2, 0.4])
            ax.tick_params(labelsize=7)
            # a failed run ends with a "last good state" snapshot at its failure time: only exact times count
            match = [p for ts, p in snaps if abs(ts - t) < 1e-6]
            if match:
                draw(ax, match[0])
            elif not shown_last and status != "completed" and snaps and snaps[-1][0] < t:
                draw(ax, snaps[-1][1])
                ax.text(0.3, 0.37, "run failed at t = %.3f s:\nlast good state" % snaps[-1][0], ha="center",
                        va="center", fontsize=8, color="#b00000")
                shown_last = True
            else:
                ax.text(0.3, 0.2, "not reached\n(run %s)" % status, ha="center", va="center", fontsize=9)
            if row == 0:
                ax.set_title("t = %.2f s" % t, fontsize=10)
            if col == 0:
                ax.set_ylabel(cell_label(name, cell) + "\n" + folder.name, fontsize=8)
    fig.suptitle(title + " (water points, soil at true diameter, groups by colour)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    print("wrote %s" % path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    cells = dict(case_cells(a.runs))
    if not cells:
        print("plot_snapshots: no runs in %s" % a.runs, file=sys.stderr)
        return 1
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    case = case_description(a.runs)
    drawn = 0
    for key, file, title in (("seed_pair", "snapshots_seed_pair.png", "Toyota & Kobayashi's pair"),
                             ("same_water_pair", "snapshots_same_water.png", "Both soil models in EMPS water")):
        pair = [c for c in case.get(key, []) if c in cells]
        if len(pair) == 2:
            panel(a.runs, [(c, cells[c]) for c in pair], out / file, title)
            drawn += 1
    if not drawn:
        panel(a.runs, list(cells.items()), out / "snapshots.png", "Dam break on a 9-8-7-6 soil pile")
    return 0


if __name__ == "__main__":
    sys.exit(main())
