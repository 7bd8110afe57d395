#!/usr/bin/python3
"""Prints the table of experiments/benchmarks/run.sh from its run folders.

  table.py OUT_DIR REPEATS "1e4 1e5 1e6"

Per run folder NAME: NAME/summary.json (timing, counts, ppe), NAME/timeseries.csv (front_x) and NAME.time
("peak_RSS_kB user_s sys_s" from /usr/bin/time); for the callgrind runs sizes_CLOUD_instructions, NAME.log
(valgrind's "Collected : N", the step loop's instructions). Medians over the repeats; the exponent is the
least-squares slope of log(time per step) against log(N); the marginal memory is d(peak RSS)/dN between the two
largest N.
"""
import csv
import json
import math
import os
import statistics
import sys
from pathlib import Path

OUT = Path(sys.argv[1])
REPEATS = int(sys.argv[2])
SCALING = sys.argv[3].split()


def load(name):
    folder = OUT / name
    try:
        summary = json.loads((folder / "summary.json").read_text())
    except (OSError, ValueError):
        return None
    rss_kb, user, system = (float(v) for v in (OUT / f"{name}.time").read_text().split()[-3:])
    rows = list(csv.DictReader(open(folder / "timeseries.csv")))
    summary["front_final"] = float(rows[-1]["front_x"]) if rows else math.nan
    summary["rss_bytes"] = rss_kb * 1024.0
    summary["cpu_s"] = user + system
    return summary


def per_particle_step(s, seconds):
    return 1e6 * seconds / (s["steps"] * s["counts"]["total"])


def textbook_row(label, runs):
    runs = [r for r in runs if r and r.get("status") == "completed"]
    if not runs:
        print(f"| {label} | - | failed | | | | | | |")
        return None
    us = statistics.median(r["timing"]["us_per_particle_step"] for r in runs)
    best = min(runs, key=lambda r: abs(r["timing"]["us_per_particle_step"] - us))
    t = best["timing"]
    loop = t["step_loop"]
    share = {k: 100.0 * t[k] / loop for k in ("neighbours", "assembly", "solve")}
    other = 100.0 - sum(share.values())
    cpu = statistics.median(per_particle_step(r, r["cpu_s"]) for r in runs)
    spread = ", ".join(f"{r['timing']['us_per_particle_step']:.2f}" for r in runs)
    print(f"| {label} | {t['threads']} | **{us:.2f}** ({spread}) | {cpu:.2f} | {share['neighbours']:.0f} / "
          f"{share['assembly']:.0f} / {share['solve']:.0f} / {other:.0f} | {best['ppe']['iterations_mean']:.1f} | "
          f"{best['front_final']:.4f} | {best['ppe']['solver']} |")
    return us


textbook = {name: load(name) for name in [f"textbook_t{t}_{k}" for t in (1, 2) for k in range(1, REPEATS + 1)]
            + ["textbook_eigen_cg_ic"]}
if any(run is not None for run in textbook.values()):  # the part was run (BENCH_SKIP leaves it out)
    print("\n## Textbook dam break (6,338 particles, 1,000 steps)\n")
    print("| case | threads | us/particle-step, median (runs) | CPU us/particle-step | neighbours / assembly / "
          "solve / other % | PPE iterations | front_x at 0.2 s | solver |")
    print("|---|---|---|---|---|---|---|---|")
    t1 = textbook_row("textbook", [textbook[f"textbook_t1_{k}"] for k in range(1, REPEATS + 1)])
    t2 = textbook_row("textbook", [textbook[f"textbook_t2_{k}"] for k in range(1, REPEATS + 1)])
    ic = textbook_row("former default solver", [textbook["textbook_eigen_cg_ic"]])
    if t1 and t2:
        print(f"\n2 threads vs 1 thread: {t1 / t2:.2f}x faster (medians)")
    if t1 and ic:
        print(f"pcg_block_mic vs eigen_cg_ic, 1 thread, same session: {ic / t1:.2f}x faster")
    alternating = [load(f"textbook_alternating_{k}") for k in range(1, REPEATS + 1)]
    alternating = [run["timing"]["alternating"] for run in alternating if run and "alternating" in run["timing"]]
    if alternating:
        print("\n2 threads vs 1 in one run, blocks of 10 steps alternately (time.alternate_threads=10):")
        print("| run | 1 thread us | 2 threads us | speed-up (totals) | speed-up, median of block pairs (quartiles) |")
        print("|---|---|---|---|---|")
        for k, a in enumerate(alternating, 1):
            q1, q3 = a["speedup_quartiles"]
            print(f"| {k} | {a['us_per_particle_step_1']:.3f} | {a['us_per_particle_step_T']:.3f} | "
                  f"{a['speedup']:.2f}x | {a['speedup_median']:.2f}x ({q1:.2f}-{q3:.2f}, {a['pairs']} pairs) |")
        medians = sorted(a["speedup_median"] for a in alternating)
        print(f"\nmedian over the runs of the block-pair medians: {medians[len(medians) // 2]:.2f}x")

scaling = [(n, load(f"scaling_{n}_{solver}"), solver) for n in SCALING for solver in ("gamg", "pcg")]
if any(s for _, s, _ in scaling):
    print("\n## Scaling: textbook dam break at larger N (a few steps from rest, 1 thread)\n")
    print("| N target | particles | solver | steps | ms per step | solve ms per step | PPE iterations | "
          "peak RSS bytes/particle | CPU s, whole run |")
    print("|---|---|---|---|---|---|---|---|---|")
    fits = {}
    for n, s, solver in scaling:
        if not s or s.get("status") != "completed":
            print(f"| {n} | | {solver} | not run / failed | | | | | |")
            continue
        particles = s["counts"]["total"]
        ms = 1e3 * s["timing"]["step_loop"] / s["steps"]
        fits.setdefault(solver, []).append((particles, ms, s["rss_bytes"]))
        print(f"| {n} | {particles} | {solver} | {s['steps']} | {ms:.1f} | "
              f"{1e3 * s['timing']['solve'] / s['steps']:.1f} | {s['ppe']['iterations_mean']:.1f} | "
              f"{s['rss_bytes'] / particles:.0f} | {s['cpu_s']:.1f} |")
    for solver, points in fits.items():
        if len(points) < 2:
            continue
        x = [math.log(p) for p, _, _ in points]
        y = [math.log(t) for _, t, _ in points]
        mx, my = statistics.fmean(x), statistics.fmean(y)
        slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
        (n1, _, m1), (n2, _, m2) = points[-2], points[-1]
        print(f"\n{solver}: time per step ~ N^{slope:.2f}; marginal memory between the two largest N "
              f"{(m2 - m1) / (n2 - n1):.0f} bytes/particle")

SIZES_REPEATS = int(os.environ.get("BENCH_SIZES_REPEATS", "5"))
sizes = [("uniform-group cloud (570 soil particles of l0 in 30 groups)", "uniform_group"),
         ("non-uniform, the seed's model (30 grains of 5 l0)", "non_uniform"),
         ("size ratio 10 (6 grains of 10 l0)", "ratio_10"),
         ("water only (the same tank and water, no soil: a uniform cloud of about the same count)", "water_only")]


def sizes_runs(cloud, tags):
    runs = [load(f"sizes_{cloud}_{tag}") for tag in tags]
    return [r for r in runs if r and r.get("status") == "completed"]


if any(sizes_runs(cloud, ["1", "former"]) for _, cloud in sizes):
    print("\n## Particle sizes (same EMPS operators and solver, the first 0.05 s after the release, before the front reaches the pile, 1 thread)\n")
    print("| cloud | solver | particles | steps | us/particle-step, median (runs) | vs uniform-group | vs water only | "
          "neighbours / solve / other us/particle-step | PPE iterations | unknowns per particle | "
          "neighbour pairs per particle | step loop s / CPU s whole run (set-up included) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")

    def median_us(cloud, tags):
        runs = sizes_runs(cloud, tags)
        return statistics.median(r["timing"]["us_per_particle_step"] for r in runs) if runs else None

    for tags in ([str(k) for k in range(1, SIZES_REPEATS + 1)], ["former"]):
        uniform, water = median_us("uniform_group", tags), median_us("water_only", tags)
        for label, cloud in sizes:
            runs = sizes_runs(cloud, tags)
            if not runs:
                if cloud != "water_only" or tags != ["former"]:
                    print(f"| {label} | | | | failed | | | | | | | |")
                continue
            us = statistics.median(r["timing"]["us_per_particle_step"] for r in runs)
            ratio = f"{us / uniform:.2f}x" if uniform else "-"
            ratio += f" | {us / water:.2f}x" if water else " | -"
            split = [statistics.median(per_particle_step(r, r["timing"][k]) for r in runs)
                     for k in ("neighbours", "solve")]
            other = us - sum(split)
            loop = statistics.median(r["timing"]["step_loop"] for r in runs)
            cpu = statistics.median(r["cpu_s"] for r in runs)
            s = runs[0]
            spread = ", ".join(f"{r['timing']['us_per_particle_step']:.2f}" for r in runs)
            print(f"| {label} | {s['ppe']['solver']} | {s['counts']['total']} | {s['steps']} | **{us:.2f}** "
                  f"({spread}) | {ratio} | {split[0]:.2f} / {split[1]:.2f} / {other:.2f} | "
                  f"{s['ppe']['iterations_mean']:.1f} | {s['ppe']['unknowns_mean'] / s['counts']['total']:.3f} | "
                  f"{s.get('neighbours', {}).get('pairs_per_particle', float('nan')):.2f} | {loop:.2f} / {cpu:.2f} |")


def instructions_run(cloud):
    name = f"sizes_{cloud}_instructions"
    try:
        summary = json.loads((OUT / name / "summary.json").read_text())
        log = (OUT / f"{name}.log").read_text()
    except (OSError, ValueError):
        return None
    counted = [line.split("Collected :")[1] for line in log.splitlines() if "Collected :" in line]
    if summary.get("status") != "completed" or not counted:
        return None
    summary["instructions"] = int(counted[-1].strip().replace(",", ""))
    return summary


counted = {cloud: instructions_run(cloud) for _, cloud in sizes}
if any(counted.values()):
    print("\n## Instructions per particle-step (callgrind, counted in the step loop only: "
          "Simulation::advance; the clouds, policies and 0.05 s of the particle-sizes part, 1 thread)\n")
    print("| cloud | particles | steps | instructions per particle-step | vs uniform-group | vs water only | "
          "PPE iterations |")
    print("|---|---|---|---|---|---|---|")

    def per_particle_step_count(s):
        return s["instructions"] / (s["steps"] * s["counts"]["total"]) if s else None

    uniform, water = (per_particle_step_count(counted[c]) for c in ("uniform_group", "water_only"))
    for label, cloud in sizes:
        s = counted[cloud]
        if not s:
            print(f"| {label} | | | failed | | | |")
            continue
        ips = per_particle_step_count(s)
        versus = [f"{ips / ref:.3f}x" if ref else "-" for ref in (uniform, water)]
        print(f"| {label} | {s['counts']['total']} | {s['steps']} | **{ips:,.0f}** | {versus[0]} | {versus[1]} | "
              f"{s['ppe']['iterations_mean']:.1f} |")
