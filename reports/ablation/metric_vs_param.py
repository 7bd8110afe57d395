#!/usr/bin/python3
"""Metric against one swept parameter, one line per value of another (a policy or the solver), one panel a metric.

Fed by the ablation sweeps (experiments/ablation/*.sweep.toml, run with `mpslab sweep`), or any sweep folder; also
called by main_effects.py. Reads only the sweep folder's results.csv. Each point is the mean over the runs with that
x and group value (the other axes averaged; failed runs included where the metric exists).

    reports/ablation/metric_vs_param.py SWEEP_OUT_DIR [--out PNG] [--x AXIS] [--group AXIS] [--where AXIS=VALUE ...]
"""
import argparse
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, str(Path(__file__).resolve().parent))
from sweep_common import Sweep, number, short  # noqa: E402

MAX_PANELS = 9


def is_numeric(sweep, axis):
    return all(math.isfinite(number(v)) for v in sweep.values(axis))


def default_axes(sweep):
    """x: the first numeric varied axis (else the one with most values); group: a policy, else the solver, else any."""
    varied = sweep.varied_axes()
    numeric = [a for a in varied if is_numeric(sweep, a)]
    x = numeric[0] if numeric else max(varied, key=lambda a: len(sweep.values(a)))
    rest = [a for a in varied if a != x]
    for prefix in ("policies.", "solver.name"):
        pick = [a for a in rest if a.startswith(prefix)]
        if pick:
            return x, max(pick, key=lambda a: len(sweep.values(a)))
    return x, (rest[0] if rest else None)


def plot(sweep, metrics, path, x=None, group=None, where=()):
    dx, dg = default_axes(sweep)
    x = x or dx
    group = group if group is not None else dg
    rows = [r for r in sweep.rows if all(r[k] == v for k, v in where)]
    xs = sweep.values(x)
    numeric = is_numeric(sweep, x)
    pos = [number(v) for v in xs] if numeric else list(range(len(xs)))
    groups = sweep.values(group) if group else [None]
    metrics = [m for m in metrics if len({number(r[m]) for r in rows if math.isfinite(number(r[m]))}) > 1]
    metrics = metrics[:MAX_PANELS]  # a metric with one value everywhere gets no panel
    if not metrics:
        return "%s: not written (no metric varies)" % path
    cols = min(3, len(metrics))
    nrows = math.ceil(len(metrics) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.5 * nrows), squeeze=False)
    for ax, m in zip(axes.flat, metrics):
        for g in groups:
            px, py = [], []
            for p, v in zip(pos, xs):
                vals = [number(r[m]) for r in rows if r[x] == v and (g is None or r[group] == g)]
                vals = [y for y in vals if math.isfinite(y)]
                if vals:
                    px.append(p)
                    py.append(sum(vals) / len(vals))
            ax.plot(px, py, "o-", ms=4, lw=1.2, label=g if g is not None else "all runs")
        ax.set_title(m, fontsize=9)
        ax.set_xlabel(short(x))
        if numeric and min(pos) > 0 and max(pos) / min(pos) >= 4:
            ax.set_xscale("log")
        if not numeric:
            ax.set_xticks(pos)
            ax.set_xticklabels(xs, rotation=30, ha="right", fontsize=7)
        positive = [line.get_ydata() for line in ax.get_lines()]
        flat = [y for ys in positive for y in ys]
        if flat and min(flat) > 0 and max(flat) / min(flat) > 50:
            ax.set_yscale("log")
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(metrics):]:
        ax.axis("off")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    title = "%s: mean per %s%s" % (sweep.folder.name, short(x), ", one line per %s" % group if group else "")
    if where:
        title += " (%s)" % ", ".join("%s=%s" % (short(k), v) for k, v in where)
    fig.suptitle(title, fontsize=10)
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 4), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.04 + 0.025 * math.ceil(len(labels) / 4), 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep")
    ap.add_argument("--out", help="PNG path (default SWEEP_OUT_DIR/metric_vs_param.png)")
    ap.add_argument("--metrics", help="comma-separated results.csv columns (default: the headline metrics present)")
    ap.add_argument("--x", help="the swept key on the horizontal axis")
    ap.add_argument("--group", help="one line per value of this swept key")
    ap.add_argument("--where", action="append", default=[], help="AXIS=VALUE: only the runs with that value")
    a = ap.parse_args()
    sweep = Sweep(a.sweep)
    where = [tuple(w.split("=", 1)) for w in a.where]
    sweep.restrict(where)
    for k in (a.x, a.group):
        if k is not None and k not in sweep.axes:
            ap.error("%s is not a swept key (%s)" % (k, ", ".join(sweep.axes)))
    metrics = sweep.metrics(a.metrics.split(",") if a.metrics else None)
    print(plot(sweep, metrics, a.out or str(Path(a.sweep) / "metric_vs_param.png"), a.x, a.group, where))


if __name__ == "__main__":
    main()
