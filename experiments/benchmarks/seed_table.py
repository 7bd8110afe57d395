#!/usr/bin/python3
"""Part 6 of experiments/benchmarks/run.sh: the seed case with each model's own policies.

  seed_table.py OUT_DIR REPEATS

Per model, the medians over the REPEATS interleaved 1-thread rounds of: us per particle-step (the step loop), its
phase split (the neighbour search and refreshes, the free-surface test with the area tests' lattice sums, the
shifting, the PPE assembly, the solve, the DEM sub-steps and the rest: viscosity, collision, correction), the PPE iterations, the steps, and the cost per particle and simulated second (us per particle-step x
steps / simulated time); each against the uniform groups' (uniform_group.toml). Then the grains' 2-thread speed-up
inside one run (time.alternate_threads=10: the median of the block pairs' ratios). A failed run is counted.
"""
import json
import statistics
import sys
from pathlib import Path

OUT = Path(sys.argv[1])
REPEATS = int(sys.argv[2])
MODELS = [("uniform groups (uniform_group.toml: classic water, dt_max 2e-4 s)", "groups"),
          ("non-uniform grains (non_uniform.toml: EMPS water, dt_max 1e-3 s)", "grains"),
          ("non-uniform grains at the groups' time step (dt_max 2e-4 s)", "grains_same_dt"),
          ("size ratio 10 (size_ratio_10.toml)", "ratio_10"),
          ("size ratio 20 (size_ratio_20.toml)", "ratio_20")]
PHASES = ("neighbours", "surface", "shifting", "assembly", "solve", "dem")


def load(name):
    try:
        return json.loads((OUT / name / "summary.json").read_text())
    except (OSError, ValueError):
        return None


def per_particle_step(s, seconds):
    return 1e6 * seconds / (s["steps"] * s["counts"]["total"])


def figures(runs):
    us = statistics.median(r["timing"]["us_per_particle_step"] for r in runs)
    phases = {k: statistics.median(per_particle_step(r, r["timing"].get(k, 0.0)) for r in runs) for k in PHASES}
    return {"us": us, "phases": phases, "iterations": statistics.median(r["ppe"]["iterations_mean"] for r in runs),
            "steps": statistics.median(r["steps"] for r in runs),
            "per_second": statistics.median(r["timing"]["us_per_particle_step"] * r["steps"] / r["simulated_time"]
                                            for r in runs),
            "particles": runs[0]["counts"]["total"], "spread": [r["timing"]["us_per_particle_step"] for r in runs]}


results = {}
for _, tag in MODELS:
    runs = [load(f"seed_{tag}_{k}") for k in range(1, REPEATS + 1)]
    done = [r for r in runs if r and r.get("status") == "completed"]
    results[tag] = (figures(done) if done else None, len(runs) - len(done))
if any(f for f, _ in results.values()):
    print("\n## The seed case, each model with its own policies (1 thread, interleaved rounds)\n")
    print("| model | particles | steps | us/particle-step, median (runs) | vs groups | neighbours / surface test / "
          "shifting / assembly / solve / DEM / other us | PPE iterations | vs groups | us per particle and simulated second | vs groups | "
          "failed |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    ref = results["groups"][0]
    for label, tag in MODELS:
        f, failed = results[tag]
        if not f:
            print(f"| {label} | | | all failed | | | | | | | {failed} |")
            continue
        p = f["phases"]
        other = f["us"] - sum(p.values())
        versus = [f"{f[k] / ref[k]:.2f}x" if ref else "-" for k in ("us", "iterations", "per_second")]
        spread = ", ".join(f"{v:.2f}" for v in f["spread"])
        print(f"| {label} | {f['particles']} | {f['steps']:.0f} | **{f['us']:.2f}** ({spread}) | {versus[0]} | "
              f"{' / '.join(f'{p[k]:.2f}' for k in PHASES)} / {other:.2f} | "
              f"{f['iterations']:.1f} | {versus[1]} | {f['per_second']:.0f} | {versus[2]} | {failed} |")
    alternating = [load(f"seed_grains_alternating_{k}") for k in range(1, REPEATS + 1)]
    alternating = [r["timing"]["alternating"] for r in alternating
                   if r and r["timing"].get("alternating", {}).get("pairs", 0) > 0]
    if alternating:
        medians = sorted(a["speedup_median"] for a in alternating)
        print(f"\nnon-uniform grains, 2 threads vs 1 in one run (blocks of 10 steps): block-pair medians "
              f"{', '.join(f'{m:.2f}x' for m in medians)}; median {medians[len(medians) // 2]:.2f}x")
