#!/usr/bin/python3
# Fed by experiments/seed_comparison/run (Toyota & Kobayashi's comparison as a factorial design, docs/method.md
# section 6): reads the run folders <runs>/<cell>/seed_<k>/ of one case and writes summary.csv (one row per cell),
# runs.csv (one row per run, with status and failure reason) and table.md.
# Settle times: Kaplan-Meier median and interquartile range of the time the soil comes to rest, failed runs and runs
# still moving at the end censored (ensemble_statistics.py), at 1 % of the run's own peak and at 1e-3 J/m. The other
# figures are medians over the completed runs; every run, failed or not, is counted.
import csv
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ensemble_statistics import ABSOLUTE_THRESHOLD, km_quantile  # noqa: E402
from run_figures import case_end, fmt, header, median_of, open_case, quartiles_of  # noqa: E402
from runs_common import cell_label  # noqa: E402

COLUMNS = ["soil_model", "water_model", "group_density", "cell", "seed_cell", "runs", "failed",
           "settle_time_median_s", "settle_time_iqr_s", "censored", "settle_time_abs_median_s",
           "settle_time_abs_iqr_s", "censored_abs", "peak_kinetic_energy_median", "centroid_travel_median_m",
           "wall_time_per_run_s", "us_per_particle_step", "ppe_iterations_mean", "particles", "fluid", "soil",
           "groups", "steps", "mass_per_body_kg", "release_kinetic_energy_max", "build"]
RUN_COLUMNS = ["cell", "seed", "status", "simulated_time_s", "particles", "steps", "wall_time_s",
               "us_per_particle_step", "ppe_iterations_mean", "peak_kinetic_energy", "settle_time_s", "settled",
               "settle_time_abs_s", "settled_abs", "centroid_travel_m", "roughness", "release_kinetic_energy",
               "max_overlap_fraction", "isolated_fluid_fraction_max", "wall_reflections", "escaped", "build",
               "reason"]


def settle_summary(runs, key):
    """(KM median, KM interquartile range, censored count) of one threshold's settle times."""
    times, events = [r[key][0] for r in runs], [r[key][1] for r in runs]
    q1, med, q3 = (km_quantile(times, events, q) for q in (0.25, 0.5, 0.75))
    return med, q3 - q1 if math.isfinite(q3) else float("inf"), sum(not e for e in events)


def cell_row(name, cell, runs, seed_cells):
    med, iqr, cens = settle_summary(runs, "relative")
    amed, aiqr, acens = settle_summary(runs, "absolute")
    row = {"soil_model": cell.get("soil_model", ""), "water_model": cell.get("water_model", ""),
           "group_density": cell.get("group_density", ""), "cell": name,
           "seed_cell": "yes" if name in seed_cells else "", "runs": len(runs),
           "failed": sum(not r["ok"] for r in runs), "settle_time_median_s": med, "settle_time_iqr_s": iqr,
           "censored": cens, "settle_time_abs_median_s": amed, "settle_time_abs_iqr_s": aiqr, "censored_abs": acens,
           "peak_kinetic_energy_median": median_of(runs, "peak_kinetic_energy"),
           "centroid_travel_median_m": median_of(runs, "centroid_travel_m"),
           "wall_time_per_run_s": median_of(runs, "wall_time_s"),
           "us_per_particle_step": median_of(runs, "us_per_particle_step"),
           "ppe_iterations_mean": median_of(runs, "ppe_iterations_mean"),
           "release_kinetic_energy_max": max((r["release_kinetic_energy"] for r in runs), default=float("nan")),
           "build": " ".join(sorted({r["build"] for r in runs if r["build"]}))}
    for k in ("particles", "fluid", "soil", "groups", "steps", "mass_per_body_kg"):
        row[k] = median_of(runs, k, completed=False)
    row["_peak_q"] = quartiles_of(runs, "peak_kinetic_energy")
    row["_travel_q"] = quartiles_of(runs, "centroid_travel_m")
    return row


def with_quartiles(median, q):
    if not math.isfinite(median):
        return "-"
    return fmt(median) + ("" if not math.isfinite(q[0]) else " (%s-%s)" % (fmt(q[0]), fmt(q[1])))


def csv_value(x):
    if isinstance(x, str):
        return x
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    if isinstance(x, float) and math.isnan(x):
        return ""
    return "%d" % x if float(x) == int(x) and abs(x) < 1e15 else "%.6g" % x


def main():
    runs_dir, case, cells, out = open_case("make_table")
    seed_cells = set(case.get("seed_pair", []))
    rows = [cell_row(name, cell, runs, seed_cells) for name, cell, runs in cells]
    with open(out / "summary.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([csv_value(r[c]) for c in COLUMNS])
    with open(out / "runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=RUN_COLUMNS, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        for name, _, runs in cells:
            for r in runs:
                w.writerow(dict(r, cell=name, settle_time_s=r["relative"][0], settled=r["relative"][1],
                                settle_time_abs_s=r["absolute"][0], settled_abs=r["absolute"][1]))

    end = case_end(runs_dir)
    lines = header(case, cells, "Toyota & Kobayashi's comparison: every cell") + [
        "", "| cell | runs (failed) | settle time 1 %%, KM median (IQR) s, censored | settle time %g J/m, KM median "
        "(IQR) s, censored | peak soil energy, median (IQR) J/m | centroid travel, median (IQR) m | particles | "
        "steps | wall time per run s | us per particle-step | PPE iterations |" % ABSOLUTE_THRESHOLD,
        "|---|---|---|---|---|---|---|---|---|---|---|"]

    def settle_text(med, iqr, cens):
        m = "not reached" if math.isinf(med) else fmt(med)
        return "%s (%s), %d" % (m, "-" if math.isinf(iqr) or math.isnan(iqr) else fmt(iqr), cens)

    for r in rows:
        label = cell_label(r["cell"], dict(r)) + (" **(seed)**" if r["seed_cell"] else "")
        lines.append("| %s | %d (%d) | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            label, r["runs"], r["failed"],
            settle_text(r["settle_time_median_s"], r["settle_time_iqr_s"], r["censored"]),
            settle_text(r["settle_time_abs_median_s"], r["settle_time_abs_iqr_s"], r["censored_abs"]),
            with_quartiles(r["peak_kinetic_energy_median"], r["_peak_q"]),
            with_quartiles(r["centroid_travel_median_m"], r["_travel_q"]),
            fmt(r["particles"]), fmt(r["steps"]), fmt(r["wall_time_per_run_s"]), fmt(r["us_per_particle_step"]),
            fmt(r["ppe_iterations_mean"])))
    lines += ["", "Settle time: the first time after which the soil kinetic energy (translation + rotation), smoothed "
              "over 0.1 s, stays at or below the threshold for at least 0.2 s before the end (%g s). Failed runs are "
              "censored at their failure, runs still moving at the end there; KM is the Kaplan-Meier estimate over "
              "all runs of the cell. The other figures are medians (interquartile range) over the completed runs. "
              "Energies and masses per metre depth (2-D). Wall times: one thread per run, two runs at a time on "
              "two cores." % end, ""]
    failed = [(name, r) for name, _, runs in cells for r in runs if not r["ok"]]
    if failed:
        lines += ["**Failed runs: %d of %d.**" % (len(failed), sum(len(runs) for _, _, runs in cells)), ""]
        for name, r in failed:
            lines.append("- %s seed %d: %s at t = %s s: %s" % (name, r["seed"], r["status"],
                                                            fmt(r["simulated_time_s"], 4), r["reason"]))
        lines.append("")
    lines.append("Per-run figures: runs.csv. Claims: claims.md. Factors: factorial.md.")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    print("wrote %s" % (out / "table.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
