#!/usr/bin/python3
"""The table of experiments/benchmarks/peers.sh: each code's whole-process wall time per particle-step (median of the
rounds, with the range), the ratio to mpslab's (of the medians, and the median of the rounds' ratios, each round's runs
being neighbours in time), peak memory, and each code's front at the end time (the same flow).

    peers_table.py OUT ROUNDS "THREADS" CODE...
"""
import csv
import glob
import json
import math
import pathlib
import re
import statistics
import sys
import tomllib
import xml.etree.ElementTree as ET


def front(kinds, points, l0):
    """mpslab's front_x: the largest fluid centre x within 2 l0 of the floor (y = 0), plus l0 / 2."""
    xs = [x for k, (x, y) in zip(kinds, points) if k == 0 and y < 2.0 * l0]
    return max(xs) + 0.5 * l0 if xs else math.nan


def mps_basic_run(folder, l0):
    """Steps (the last step line of the log) and the front of the last CSV output (its own particle types)."""
    steps = [int(m.group(1)) for m in re.finditer(r"^(\d+): dt=", (folder.parent / f"{folder.name}.log").read_text(),
                                                  re.M)]
    last = sorted(glob.glob(str(folder / "output" / "csv" / "output_*.csv")))[-1]
    with open(last) as f:
        f.readline()  # the time
        f.readline()  # the particle count
        rows = list(csv.DictReader(f))
    kinds = [0 if int(r["type"]) == 1 else 2 for r in rows]
    return steps[-1], front(kinds, [(float(r["x"]), float(r["y"])) for r in rows], l0)


def polymps_run(folder, kinds, l0, steps):
    """PolyMPS runs until its time passes final_time = end + dt / 2, so steps + 1 steps, and writes the state after
    `steps` steps last. Its VTU has no particle type: the types are the grid's, in the grid's order."""
    last = sorted(glob.glob(str(folder / "output" / "output*.vtu")))[-1]
    # PolyMPS's VTU declares xmlns='VTK', so its tags carry that namespace.
    arrays = {a.get("Name"): a.text.split() for a in ET.parse(last).getroot().iter() if a.tag.endswith("DataArray")}
    pos = [float(v) for v in arrays["Position"]]
    if len(pos) != 3 * len(kinds):
        return steps + 1, math.nan
    return steps + 1, front(kinds, [(pos[3 * i], pos[3 * i + 1]) for i in range(len(kinds))], l0)


def main():
    out, rounds, threads, codes = pathlib.Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3].split(), sys.argv[4:]
    cloud = json.loads((out / "cloud" / "summary.json").read_text())
    resolved = tomllib.loads((out / "cloud" / "resolved.toml").read_text())
    particles = cloud["counts"]["total"]
    l0, end, dt = resolved["particles"]["l0"], resolved["time"]["end"], resolved["time"]["dt"]
    planned = round(end / dt)
    vtu = ET.parse(out / "cloud" / "snapshot_0000.vtu").getroot()
    kinds = [int(v) for a in vtu.iter("DataArray") if a.get("Name") == "kind" for v in a.text.split()]
    print(f"\n{particles} particles, {planned} steps of {dt:g} s; us per particle-step = whole-process wall time / "
          f"(steps x particles)")
    print("| code | threads | us per particle-step (median, range) | peer / mpslab (medians) | "
          "peer / mpslab (median of rounds) | peak RSS (MB) | steps | front at the end (m) | failed |")
    print("|---|---|---|---|---|---|---|---|---|")
    for t in threads:
        cost = {}
        rows = {}
        for code in codes:
            figures, rss, fronts, failed, steps_seen = {}, [], [], 0, set()
            for r in range(1, rounds + 1):
                name = f"{code}_t{t}_{r}"
                timing = out / f"{name}.time"
                if not timing.exists():
                    failed += 1
                    continue
                wall, peak = timing.read_text().split()[-2:]
                if code == "mpslab":
                    summary = json.loads((out / name / "summary.json").read_text())
                    steps = summary["steps"]
                    rows_ = list(csv.DictReader(open(out / name / "timeseries.csv")))
                    end_front = float(rows_[-1]["front_x"])
                elif code == "mps_basic":
                    steps, end_front = mps_basic_run(out / name, l0)
                else:
                    steps, end_front = polymps_run(out / name, kinds, l0, planned)
                figures[r] = float(wall) * 1e6 / (steps * particles)
                rss.append(int(peak) / 1024)
                fronts.append(end_front)
                steps_seen.add(steps)
            cost[code] = figures
            rows[code] = (rss, fronts, failed, steps_seen)
        for code in codes:
            figures = cost[code]
            rss, fronts, failed, steps_seen = rows[code]
            if not figures:
                print(f"| {code} | {t} | all runs failed | | | | | | {failed} |")
                continue
            med = statistics.median(figures.values())
            if code == "mpslab" or not cost["mpslab"]:
                ratio = ratio_rounds = "1" if code == "mpslab" else "n/a"
            else:
                ratio = f"{med / statistics.median(cost['mpslab'].values()):.2f}"
                paired = [figures[r] / cost["mpslab"][r] for r in figures if r in cost["mpslab"]]
                ratio_rounds = f"{statistics.median(paired):.2f}" if paired else "n/a"
            print(f"| {code} | {t} | {med:.2f} ({min(figures.values()):.2f}-{max(figures.values()):.2f}) | {ratio} | "
                  f"{ratio_rounds} | {statistics.median(rss):.0f} | {'/'.join(map(str, sorted(steps_seen)))} | "
                  f"{statistics.median(fronts):.4f} | {failed} |")


if __name__ == "__main__":
    main()
