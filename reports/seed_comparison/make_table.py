#!/usr/bin/python3
# Fed by experiments/seed_comparison/run (the seed comparison, docs/method.md section 6): reads the run folders
# <runs>/<model>/seed_<k>/summary.json (+ resolved.toml) of one case and writes summary.csv (one row per model,
# medians over the ensemble), runs.csv (one row per run, with status and failure reason) and table.md.
# Medians are over the runs that completed; when none completed, over all runs (and table.md says so). The settle
# times with censoring, and the claims, are claims.py's.
import argparse
import csv
import math
import sys
import tomllib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ensemble_statistics import settle  # noqa: E402
from runs_common import LABELS, MODELS, case_description, model_runs, summary, timeseries  # noqa: E402

COLUMNS = ["model", "ensemble", "fluid", "soil", "wall", "dummy", "groups", "soil_mass_per_grain_kg", "steps",
           "wall_time_s", "us_per_particle_step", "ppe_iterations_mean", "soil_peak_kinetic_energy", "settle_time_s",
           "settle_time_s_iqr", "settle_time_5pct_s", "soil_centroid_travel_m"]


def mass_per_grain(folder, counts):
    """Mass of one grain or one group per metre depth (MPS particle volume L^2), from resolved.toml."""
    cfg = tomllib.loads((Path(folder) / "resolved.toml").read_text())["soil"]
    if cfg.get("model") == "groups":
        members = counts["soil"] / max(1, counts["groups"])
        return members * cfg["density"] * cfg["member_diameter"] ** 2
    return cfg["density"] * cfg["diameter"] ** 2


def run_row(model, folder):
    s = summary(folder)
    c = s.get("counts", {})
    soil = s.get("soil", {})
    ts = timeseries(folder)
    t, e = ts.get("t", []), ts.get("soil_kinetic_energy", [])
    settle_1, settle_5 = settle(t, e, relative=0.01), settle(t, e, relative=0.05)
    return {"model": model, "seed": folder.name.split("_")[1], "status": s.get("status", ""),
            "simulated_time_s": s.get("simulated_time", float("nan")), "reason": s.get("reason", ""),
            "fluid": c.get("fluid"), "soil": c.get("soil"), "wall": c.get("wall"), "dummy": c.get("dummy"),
            "groups": c.get("groups"), "soil_mass_per_grain_kg": mass_per_grain(folder, c),
            "steps": s.get("steps"), "wall_time_s": s.get("wall_time_s"),
            "us_per_particle_step": s.get("timing", {}).get("us_per_particle_step"),
            "ppe_iterations_mean": s.get("ppe", {}).get("iterations_mean"),
            "soil_peak_kinetic_energy": soil.get("peak_kinetic_energy"),
            "settle_time_s": settle_1[0], "settled": settle_1[1], "settle_time_5pct_s": settle_5[0],
            "soil_centroid_travel_m": soil.get("centroid_travel_m"),
            "max_overlap_fraction": soil.get("max_overlap_fraction"),
            "isolated_fluid_fraction_max": s.get("validation", {}).get("isolated_fluid_fraction_max"),
            "isolated_fluid_fraction_mean": s.get("validation", {}).get("isolated_fluid_fraction_mean"),
            "soil_vertical_force_ratio": s.get("validation", {}).get("soil_vertical_force_ratio"),
            "escaped": s.get("escaped"), "build": s.get("build", {}).get("git_revision", "")}


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def finite(rows, key):
    v = [num(r[key]) for r in rows]
    return [x for x in v if math.isfinite(x)]


def median(rows, key):
    v = finite(rows, key)
    return float(np.median(v)) if v else float("nan")


def iqr(rows, key):
    """(25th, 75th) percentiles, or NaNs for fewer than two values."""
    v = finite(rows, key)
    return (float(np.percentile(v, 25)), float(np.percentile(v, 75))) if len(v) > 1 else (float("nan"),) * 2


def g(x, digits=4):
    if isinstance(x, str):
        return x
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if isinstance(x, int) or (isinstance(x, float) and x == int(x) and abs(x) >= 10):
        return "%d" % x
    return "%.*g" % (digits, x)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True, help="case folder: <runs>/<model>/seed_<k>/")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    case = case_description(a.runs)

    all_runs, model_rows, notes = [], [], []
    for model in MODELS:
        runs = [run_row(model, f) for f in model_runs(a.runs, model)]
        if not runs:
            continue
        all_runs += runs
        done = [r for r in runs if r["status"] == "completed"]
        use = done if done else runs
        if len(done) < len(runs):
            notes.append("%s: %d of %d runs completed%s" % (model, len(done), len(runs),
                                                           "" if done else " (means over failed runs)"))
        row = {"model": model, "ensemble": len(use)}
        for k in ["fluid", "soil", "wall", "dummy", "groups", "soil_mass_per_grain_kg", "steps", "wall_time_s",
                  "us_per_particle_step", "ppe_iterations_mean", "soil_peak_kinetic_energy", "settle_time_s",
                  "settle_time_5pct_s", "soil_centroid_travel_m"]:
            row[k] = median(use, k)
        for k in ["fluid", "soil", "wall", "dummy", "groups", "steps"]:
            row[k] = int(round(row[k])) if math.isfinite(row[k]) else row[k]
        q = iqr(use, "settle_time_s")
        row["settle_time_s_iqr"] = q[1] - q[0]
        row["_settle_iqr"] = q
        row["_peak_iqr"] = iqr(use, "soil_peak_kinetic_energy")
        row["_travel_iqr"] = iqr(use, "soil_centroid_travel_m")
        row["_settle5_iqr"] = iqr(use, "settle_time_5pct_s")
        row["_settled"] = sum(1 for r in use if r["settled"])
        row["_failed"] = len(runs) - len(done)
        row["_completed"] = len(done)
        row["_sim_time"] = median(runs, "simulated_time_s")
        worst = lambda k: max([num(r[k]) for r in runs if math.isfinite(num(r[k]))], default=float("nan"))  # noqa
        row["_overlap_max"] = worst("max_overlap_fraction")
        row["_spray_max"] = worst("isolated_fluid_fraction_max")
        model_rows.append(row)

    with open(out / "summary.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in model_rows:
            w.writerow([r[c] if isinstance(r[c], (str, int)) else ("%.6g" % r[c]) for c in COLUMNS])
    run_cols = ["model", "seed", "status", "simulated_time_s", "fluid", "soil", "groups", "steps", "wall_time_s",
                "us_per_particle_step", "ppe_iterations_mean", "soil_peak_kinetic_energy", "settle_time_s",
                "settled", "settle_time_5pct_s", "soil_centroid_travel_m", "max_overlap_fraction",
                "isolated_fluid_fraction_max", "isolated_fluid_fraction_mean", "soil_vertical_force_ratio", "escaped",
                "build", "reason"]
    with open(out / "runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=run_cols, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        w.writerows(all_runs)

    lines = ["# Seed comparison: uniform-group vs non-uniform soil", ""]
    if case:
        lines += ["Case `%s`: ensemble N = %s per model (pile perturbation %s grain diameters, seeds 1..N), end %s s%s." %
                  (case.get("case"), case.get("ensemble"), case.get("perturbation"), case.get("end_s"),
                   (", settings " + ", ".join("`%s`" % s for s in case["sets"])) if case.get("sets") else ""),
                  "Command: `%s`." % case.get("command", ""), ""]
    lines += ["| | " + " | ".join(LABELS[r["model"]] for r in model_rows) + " |",
              "|---|" + "---|" * len(model_rows)]

    def add(name, fn):
        lines.append("| %s | %s |" % (name, " | ".join(fn(r) for r in model_rows)))

    pm = lambda r, k, s: g(r[k]) + ("" if not math.isfinite(r[s][0]) else " (%s-%s)" % (g(r[s][0], 3),  # noqa
                                                                                       g(r[s][1], 3)))
    add("runs (completed / failed)", lambda r: "%d / %d" % (r["_completed"], r["_failed"]))
    add("simulated time reached (s)", lambda r: g(r["_sim_time"]))
    add("fluid / soil / wall / dummy particles", lambda r: "%s / %s / %s / %s" % tuple(g(r[k]) for k in
                                                                                   ["fluid", "soil", "wall", "dummy"]))
    add("groups", lambda r: g(r["groups"]))
    add("mass per grain or group (kg per m depth)", lambda r: g(r["soil_mass_per_grain_kg"]))
    add("steps", lambda r: g(r["steps"]))
    add("wall time (s)", lambda r: g(r["wall_time_s"]))
    add("us per particle-step", lambda r: g(r["us_per_particle_step"]))
    add("PPE iterations (mean)", lambda r: g(r["ppe_iterations_mean"]))
    add("soil peak kinetic energy (J/m, smoothed 0.1 s)", lambda r: pm(r, "soil_peak_kinetic_energy", "_peak_iqr"))
    nf = lambda r, f: "n/a: no run completed" if not r["_completed"] else f(r)  # noqa: E731
    add("settle time 1 % (s)", lambda r: nf(r, lambda r: pm(r, "settle_time_s", "_settle_iqr")))
    add("settled by the end (runs)", lambda r: "%d of %d" % (r["_settled"], r["ensemble"]))
    add("settle time 5 % (s)", lambda r: nf(r, lambda r: pm(r, "settle_time_5pct_s", "_settle5_iqr")))
    add("soil centroid travel (m)", lambda r: pm(r, "soil_centroid_travel_m", "_travel_iqr"))
    add("largest DEM overlap, worst run (% of the smaller diameter)", lambda r: g(100 * r["_overlap_max"], 2))
    add("isolated fluid particles, worst run's peak (%)", lambda r: g(100 * r["_spray_max"], 2))
    lines += ["", "Median (interquartile range) over the completed runs. Settle time: the first time after which the soil "
              "kinetic energy, translation + rotation, smoothed over 0.1 s, stays at or below 1 % (5 %) of its peak, "
              "for at least 0.2 s; a run not settled reports its end (ensemble_statistics.py, the rule of summary.json "
              "in current builds). With censoring, an absolute threshold and the claims' statistics: claims.md. Energies and masses are per metre depth (2D).",
              ""]
    failed = [r for r in all_runs if r["status"] != "completed"]
    if notes or failed:
        lines += ["**Not every run completed.** " + "; ".join(notes) + ".", ""]
        for r in failed:
            lines.append("- %s seed %s: %s at t = %s s: %s" % (r["model"], r["seed"], r["status"],
                                                             g(num(r["simulated_time_s"])), r["reason"]))
        lines.append("")
    builds = sorted({r["build"] for r in all_runs if r["build"]})
    if builds:
        lines += ["mpslab builds of the runs (build.git_revision in summary.json): %s." % ", ".join("`%s`" % b for b in builds),
                  ""]
    lines.append("Per-run figures: runs.csv. Claims: claims.md. Figures: snapshots.png, soil_energy.png, kaplan_meier.png.")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    print("wrote %s" % (out / "table.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
