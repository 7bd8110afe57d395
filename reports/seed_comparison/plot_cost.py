#!/usr/bin/python3
# Fed by experiments/seed_comparison/run: reads the run folders of one case and draws cost.png, per cell the wall time
# per run and per particle-step (median and interquartile range over the completed runs, one thread per run), with
# the particle count and the steps to the end written on the bars. Toyota & Kobayashi's cost claim is per run.
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_figures import case_builds, case_figures, median_of, quartiles_of  # noqa: E402
from runs_common import cell_label  # noqa: E402

COLORS = {"grains": "#c8641e", "groups": "#1f5fbf", "": "#7f7f7f"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    cells = [(n, c, rs) for n, c, rs in case_figures(a.runs) if any(r["ok"] for r in rs)]
    if not cells:
        print("plot_cost: no completed runs in %s" % a.runs, file=sys.stderr)
        return 1
    fig, axes = plt.subplots(1, 2, figsize=(12, 0.45 * len(cells) + 1.8), sharey=True)
    y = np.arange(len(cells))
    for ax, key, title in ((axes[0], "wall_time_s", "wall time per run (s)"),
                           (axes[1], "us_per_particle_step", "us per particle-step")):
        med = [median_of(rs, key) for _, _, rs in cells]
        q = [quartiles_of(rs, key) for _, _, rs in cells]
        err = np.array([[m - lo if np.isfinite(lo) else 0 for m, (lo, _) in zip(med, q)],
                        [hi - m if np.isfinite(hi) else 0 for m, (_, hi) in zip(med, q)]])
        ax.barh(y, med, xerr=err, color=[COLORS[c.get("soil_model", "")] for _, c, _ in cells], alpha=0.8,
                error_kw={"lw": 0.8})
        if key == "wall_time_s":
            for k, (_, _, rs) in enumerate(cells):
                ax.text(med[k], k, "  %d particles, %d steps" % (median_of(rs, "particles"), median_of(rs, "steps")),
                        va="center", fontsize=7)
        ax.set_xlabel(title)
        ax.grid(alpha=0.3, axis="x")
    axes[0].set_yticks(y)
    axes[0].set_yticklabels(["%s (%d runs)" % (cell_label(n, c), sum(r["ok"] for r in rs)) for n, c, rs in cells],
                            fontsize=8)
    axes[0].invert_yaxis()
    fig.suptitle("Cost per cell: median and IQR over the completed runs, one thread per run, two runs at a time "
                 "(build %s)" % ", ".join(case_builds(cells)), fontsize=9)
    fig.tight_layout()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "cost.png", dpi=130)
    print("wrote %s" % (out / "cost.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
