# The figures of one seed-comparison run, and of every run of a case by cell, shared by the report scripts: status and
# failure, particle counts, cost, the soil's peak energy and travel, its energy at the release, the settle times with
# censoring at both thresholds (ensemble_statistics.py) and the roughness of its energy curve. Reads only run folders.
import math
import tomllib
from pathlib import Path

import numpy as np

from ensemble_statistics import ABSOLUTE_THRESHOLD, settle
from runs_common import case_cells, case_description, cell_runs, moving_average, summary, timeseries


def mass_per_body(folder, counts):
    """Mass of one grain or one group per metre depth (MPS particle volume L^2), from resolved.toml."""
    try:
        cfg = tomllib.loads((Path(folder) / "resolved.toml").read_text())["soil"]
    except (OSError, KeyError, tomllib.TOMLDecodeError):
        return float("nan")
    if cfg.get("model") == "groups":
        members = counts.get("soil", 0) / max(1, counts.get("groups", 0))
        return members * cfg["density"] * cfg["member_diameter"] ** 2
    return cfg["density"] * cfg["diameter"] ** 2


def roughness(t, e):
    """rms(E - E_0.1s) / max(E_0.1s): how much the soil's energy jitters about its 0.1 s mean."""
    if len(t) < 3:
        return float("nan")
    smooth = moving_average(t, e, 0.1)
    return float(np.sqrt(np.mean((e - smooth) ** 2)) / smooth.max()) if smooth.max() > 0 else 0.0


def run_figures(folder):
    s = summary(folder)
    ts = timeseries(folder)
    t, e = ts.get("t", np.array([])), ts.get("soil_kinetic_energy", np.array([]))
    ok = s.get("status") == "completed"
    counts, soil, timing = s.get("counts", {}), s.get("soil", {}), s.get("timing", {})
    particles = sum(counts.get(k, 0) for k in ("fluid", "soil", "wall", "dummy"))
    return {"seed": int(Path(folder).name.split("_")[1]), "status": s.get("status", ""), "ok": ok,
            "reason": s.get("reason", ""), "simulated_time_s": s.get("simulated_time", float("nan")),
            "fluid": counts.get("fluid"), "soil": counts.get("soil"), "wall": counts.get("wall"),
            "dummy": counts.get("dummy"), "groups": counts.get("groups"), "particles": particles,
            "mass_per_body_kg": mass_per_body(folder, counts), "steps": s.get("steps"),
            "wall_time_s": s.get("wall_time_s", float("nan")),
            "us_per_particle_step": timing.get("us_per_particle_step", float("nan")),
            "ppe_iterations_mean": s.get("ppe", {}).get("iterations_mean", float("nan")),
            "peak_kinetic_energy": soil.get("peak_kinetic_energy", float("nan")),
            "centroid_travel_m": soil.get("centroid_travel_m", float("nan")),
            "release_kinetic_energy": soil.get("kinetic_energy_at_release", float(e[0]) if len(e) else float("nan")),
            "max_overlap_fraction": soil.get("max_overlap_fraction", float("nan")),
            "isolated_fluid_fraction_max": s.get("validation", {}).get("isolated_fluid_fraction_max", float("nan")),
            "wall_reflections": s.get("wall_reflections", 0), "escaped": s.get("escaped", 0),
            "relative": settle(t, e, relative=0.01), "absolute": settle(t, e, absolute=ABSOLUTE_THRESHOLD),
            "roughness": roughness(t, e) if ok else float("nan"),
            "build": s.get("build", {}).get("git_revision", "")}


def open_case(script):
    """A report script's arguments (--runs CASE --out FOLDER) and what it reads: (runs folder, case description,
    [(name, cell, [run figures])], the output folder, made); exits with 1 when the case has no runs."""
    import argparse
    import sys
    ap = argparse.ArgumentParser(description="%s: reads the run folders of one seed-comparison case" % script)
    ap.add_argument("--runs", required=True, help="case folder: <runs>/<cell>/seed_<k>/")
    ap.add_argument("--out", required=True, help="report folder")
    a = ap.parse_args()
    cells = case_figures(a.runs)
    if not cells:
        print("%s: no runs in %s" % (script, a.runs), file=sys.stderr)
        sys.exit(1)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    return a.runs, case_description(a.runs), cells, out


def case_figures(case_dir):
    """[(name, cell, [run figures])] of every cell of a case that has runs."""
    return [(name, cell, [run_figures(f) for f in cell_runs(case_dir, name)]) for name, cell in case_cells(case_dir)]


def case_end(case_dir):
    return float(case_description(case_dir).get("end_s", 5.0))


def case_builds(cells):
    return sorted({r["build"] for _, _, runs in cells for r in runs if r["build"]})


def finite(values):
    return [float(x) for x in values if x is not None and isinstance(x, (int, float)) and math.isfinite(x)]


def median_of(runs, key, completed=True):
    v = finite(r[key] for r in runs if r["ok"] or not completed)
    return float(np.median(v)) if v else float("nan")


def quartiles_of(runs, key, completed=True):
    v = finite(r[key] for r in runs if r["ok"] or not completed)
    return (float(np.percentile(v, 25)), float(np.percentile(v, 75))) if len(v) > 1 else (float("nan"),) * 2


def fmt(x, digits=3):
    if isinstance(x, str):
        return x
    if x is None or not math.isfinite(x):
        return "-"
    if isinstance(x, int) or abs(x) >= 1000 or (x == int(x) and abs(x) >= 100):
        return "%d" % round(x)
    return "%.*g" % (digits, x)


def header(case, cells, what):
    """The lines every report file opens with: what, the build of its runs, the date and the command."""
    import datetime
    import subprocess
    builds = case_builds(cells)
    here = Path(__file__).resolve().parent
    # The scripts' revision, "-dirty" when a tracked file outside reports/ differs from it (the report being written
    # changes files under reports/ itself).
    git = ["git", "-C", str(here)]
    scripts = subprocess.run(git + ["describe", "--always"], capture_output=True, text=True).stdout.strip()
    changed = subprocess.run(git + ["status", "--porcelain", "--untracked-files=no", "--", ":(top)", ":(top,exclude)reports"],
                             capture_output=True, text=True).stdout.strip()
    scripts = (scripts + ("-dirty" if changed else "")) if scripts else "unknown"
    return ["# %s" % what, "",
            "Build of the runs: %s; report scripts at `%s`. Written on %s by `%s` (case `%s`, N = %s per cell, "
            "end %s s%s)." % (
                ", ".join("`%s`" % b for b in builds) or "none", scripts,
                datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d"),
                case.get("command", "?"), case.get("case", "?"), case.get("ensemble", "?"), case.get("end_s", "?"),
                (", settings " + ", ".join("`%s`" % s for s in case["sets"])) if case.get("sets") else "")] + \
        incomplete(case, cells)


def incomplete(case, cells):
    """A warning line when the case has fewer runs than its design asks for, else nothing."""
    planned = int(case.get("ensemble", 0)) * len(case.get("cells", []))
    done = sum(len(runs) for _, _, runs in cells)
    if not planned or done >= planned:
        return []
    per_cell = sorted({len(runs) for _, _, runs in cells})
    return ["", "**Incomplete: %d of the design's %d runs are done (%s per cell); every figure here is over the runs "
            "done; `experiments/seed_comparison/run --design %s` resumes the design.**" % (
                done, planned, "-".join(str(n) for n in (per_cell[0], per_cell[-1])) if len(per_cell) > 1
                else str(per_cell[0]), case.get("design", "full"))]
