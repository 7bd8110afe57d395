#!/usr/bin/python3
"""Main effects of a sweep: for each swept axis and each scalar metric, the spread of the per-value means.

Fed by the ablation sweeps (experiments/ablation/*.sweep.toml run with `mpslab sweep`), or any sweep folder. Reads
only the sweep folder: results.csv, results.md and the run folders' summary.json. Writes main_effects.md and
main_effects.csv into --out, and metric_vs_param.png through reports/ablation/metric_vs_param.py (unless --no-plot).

    reports/ablation/main_effects.py SWEEP_OUT_DIR [--out reports/ablation/<name>/] [--metrics a,b] [--note TEXT]

Per axis value the mean of a metric is over the runs with that value and a finite metric, failed runs included (a
failed run's steps, peak soil energy or cost are still measured); "completed" (1 or 0 per run) gives the fraction
of runs completed. spread = max - min of the per-value means; relative = spread / |mean of the metric over all
runs|. In an unbalanced design (a shard, refused runs) these are marginal means over the runs present.
"""
import argparse
import csv
import math
import re
import sys
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from sweep_common import Sweep, fmt, group_means, mean, number, short  # noqa: E402


def effects(sweep, metrics):
    """[(metric, axis, {value: (mean, n)}, spread, relative)], axes ranked by spread within each metric."""
    out = []
    for m in metrics:
        grand = mean([number(r[m]) for r in sweep.rows])
        rows = []
        for axis in sweep.varied_axes():
            per = group_means(sweep.rows, axis, sweep.values(axis), m)
            ms = [x for x, n in per.values() if n > 0]
            spread = max(ms) - min(ms) if len(ms) >= 2 else math.nan
            rel = spread / abs(grand) if grand and math.isfinite(grand) else math.nan
            rows.append((m, axis, per, spread, rel))
        rows.sort(key=lambda e: -e[3] if math.isfinite(e[3]) else math.inf)
        out.extend(rows)
    return out


def reason_kind(reason):
    """A failure reason without its numbers, step and particle ids: the kind of failure."""
    text = re.sub(r"^step \d+ t = [-+0-9.e]+ s: ", "", reason)
    text = re.sub(r"\([^)]*\)", "(...)", text)
    return re.sub(r"[-+]?\d[\d.e+-]*", "#", text).strip()


def write_csv(path, table):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["metric", "axis", "rank", "spread", "relative_spread", "values_with_data", "per_value_means"])
        rank, last = 0, None
        for m, axis, per, spread, rel in table:
            rank = rank + 1 if m == last else 1
            last = m
            cells = "; ".join("%s=%s (n=%d)" % (v, fmt(x), n) for v, (x, n) in per.items())
            w.writerow([m, axis, rank, fmt(spread), fmt(rel), sum(1 for _, n in per.values() if n), cells])


def markdown(sweep, table, metrics, a):
    rows = sweep.rows
    done = sum(r["completed"] == "1" for r in rows)
    wall = [number(r.get("wall_time_s")) for r in rows]
    total = sum(x for x in wall if math.isfinite(x))
    plan = sweep.plan_count()
    lines = ["# Main effects: %s" % sweep.folder.name, ""]
    if a.note:
        lines += ["**%s**" % a.note, ""]
    if sweep.where:
        lines += ["Only the runs with %s." % ", ".join("`%s` = %s" % w for w in sweep.where), ""]
    capped = sum(r["capped"] == "1" for r in rows)
    lines += ["- Runs: %d with a summary%s; %d completed (reached time.end), %d capped by time.max_steps, %d failed." % (
        len(rows), " of %d in the plan" % plan if plan else "", done, capped, len(rows) - done - capped),
        "- Time: %.0f s of run wall time in total (sum of summary.json `wall_time_s`, %.1f min; one thread per run"
        " so about as many core-minutes), %.1f s mean, %.1f s max per run." % (
            total, total / 60, total / max(1, len(rows)), max([x for x in wall if math.isfinite(x)] or [0]))]
    if a.elapsed:
        lines.append("- Sweep wall clock: %s." % a.elapsed)
    lines.append("- Build: %s (summary.json `build.git_revision`)." % ", ".join(sweep.builds()))
    if a.command:
        lines.append("- Command: `%s`" % a.command)
    fixed = sweep.fixed_axes()
    lines.append("- Swept: %s; fixed: %s." % (
        ", ".join("`%s` (%d values)" % (x, len(sweep.values(x))) for x in sweep.varied_axes()) or "none",
        ", ".join("`%s` = %s" % kv for kv in fixed.items()) or "none"))
    lines += ["", "Per axis value, the mean over the runs with that value (failed runs included where the metric "
              "exists; a run that made no step counts only in completed, capped, simulated_time, steps, wall_time_s and counts); spread = max - min of those means, relative = spread / |mean over all runs|.", "",
              "## Axis that moves each metric most", "",
              "| metric | top axis | spread | relative | 2nd axis | spread | relative |", "|---|---|---|---|---|---|---|"]
    for m in metrics:
        ranked = [e for e in table if e[0] == m]
        cells = []
        for e in ranked[:2]:
            cells += ["`%s`" % e[1], fmt(e[3]), fmt(e[4])]
        cells += [""] * (6 - len(cells))
        lines.append("| %s | %s |" % (m, " | ".join(cells)))
    lines += ["", "## Runs completed per axis value", "", "| axis | value | runs | completed | capped | failed |",
              "|---|---|---|---|---|---|"]
    for axis in sweep.varied_axes():
        for v in sweep.values(axis):
            sel = [r for r in rows if r[axis] == v]
            ok = sum(r["completed"] == "1" for r in sel)
            cap = sum(r["capped"] == "1" for r in sel)
            lines.append("| %s | %s | %d | %d | %d | %d |" % (axis, v, len(sel), ok, cap, len(sel) - ok - cap))
    lines += ["", "## Per-value means", ""]
    for m in metrics:
        lines += ["### %s" % m, "", "| axis | per-value mean (runs with data) | spread | relative |", "|---|---|---|---|"]
        for e in (e for e in table if e[0] == m):
            cells = ", ".join("%s: %s (%d)" % (v, fmt(x), n) for v, (x, n) in e[2].items())
            lines.append("| %s | %s | %s | %s |" % (short(e[1]), cells, fmt(e[3]), fmt(e[4])))
        lines.append("")
    kinds = Counter(reason_kind(r.get("reason", "")) for r in rows if r["status"] == "failed")
    if kinds:
        lines += ["## Failure reasons (numbers removed)", "", "| runs | reason |", "|---|---|"]
        lines += ["| %d | %s |" % (n, k.replace("|", "/")) for k, n in kinds.most_common()]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep", help="a sweep output folder (with results.csv)")
    ap.add_argument("--out", help="report folder (default reports/ablation/<sweep folder name>)")
    ap.add_argument("--metrics", help="comma-separated results.csv columns (default: the headline metrics present)")
    ap.add_argument("--note", help="a line shown in bold at the top (e.g. REDUCED: shard 1/7)")
    ap.add_argument("--command", help="the command that made the sweep, quoted in the report")
    ap.add_argument("--elapsed", help="the sweep's wall-clock time, quoted in the report")
    ap.add_argument("--where", action="append", default=[],
                    help="AXIS=VALUE: only the runs with that value (repeatable), e.g. a balanced subset")
    ap.add_argument("--no-plot", action="store_true", help="do not write metric_vs_param.png")
    ap.add_argument("--x", help="metric_vs_param.png: axis on the horizontal (see metric_vs_param.py)")
    ap.add_argument("--group", help="metric_vs_param.png: one line per value of this axis")
    ap.add_argument("--plot-metrics", help="metric_vs_param.png: these metrics (default the table's first 9)")
    a = ap.parse_args()
    sweep = Sweep(a.sweep)
    sweep.restrict([tuple(w.split("=", 1)) for w in a.where])
    out = Path(a.out) if a.out else HERE / sweep.folder.name
    out.mkdir(parents=True, exist_ok=True)
    metrics = sweep.metrics(a.metrics.split(",") if a.metrics else None)
    if not sweep.varied_axes():
        raise SystemExit("%s: no swept key takes more than one value" % a.sweep)
    table = effects(sweep, metrics)
    write_csv(out / "main_effects.csv", table)
    (out / "main_effects.md").write_text(markdown(sweep, table, metrics, a))
    print(out / "main_effects.md")
    if not a.no_plot:
        import metric_vs_param
        shown = sweep.metrics(a.plot_metrics.split(",")) if a.plot_metrics else metrics
        print(metric_vs_param.plot(sweep, shown, out / "metric_vs_param.png", a.x, a.group, sweep.where))


if __name__ == "__main__":
    main()
