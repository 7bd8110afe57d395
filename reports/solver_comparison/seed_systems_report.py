#!/usr/bin/python3
"""The seed-system solver comparison as a table: seed_systems.md from one run folder of
experiments/solver_comparison/seed_systems.sh (cases.csv, run.txt, the dump runs' summary.json).

    /usr/bin/python3 reports/solver_comparison/seed_systems_report.py RUN_DIR OUT_FILE

Per system (model and dump time): every configuration's iterations, set-up, solve and total time in ms
(medians of the repeats) and true residual; then the iteration ratio of the EMPS system to the classic
one at the same time for each solver that runs on both, with the mpslab pair (pcg_symmetrised_mic on the
EMPS matrix against pcg_block_mic on the classic one) first.
"""
import csv
import json
import statistics
import sys
from collections import defaultdict
from pathlib import Path

MODELS = {"non_uniform": "EMPS grains (non_uniform)", "uniform_group": "classic groups (uniform_group)"}
# The EMPS configuration against the classic one that it stands beside.
PAIRS = [("pcg_symmetrised_mic", "pcg_block_mic"), ("eigen_bicgstab_ilut", "eigen_bicgstab_ilut"),
         ("petsc_gmres_gamg", "petsc_gmres_gamg"), ("petsc_gmres_hypre", "petsc_gmres_hypre"),
         ("petsc_bcgs_hypre", "petsc_bcgs_hypre"), ("petsc_bcgs_ilu", "petsc_bcgs_ilu"),
         ("umfpack", "umfpack")]


def read_cases(run):
    cases = defaultdict(list)
    with open(run / "cases.csv", newline="") as f:
        for row in csv.DictReader(f):
            cases[(row["kind"], row["config"])].append(row)
    return cases


def summarise(rows):
    ok = [r for r in rows if r["status"] == "ok"]
    if not ok:
        return {"status": rows[0]["status"], "n": int(rows[0]["n"]), "nnz": int(rows[0]["nnz"])}
    ms = lambda key: 1e3 * statistics.median(float(r[key]) for r in ok)  # noqa: E731
    return {"status": "ok", "n": int(ok[0]["n"]), "nnz": int(ok[0]["nnz"]), "iterations":
            int(ok[0]["iterations"]), "setup": ms("setup_s"), "solve": ms("solve_s"),
            "total": ms("total_s"), "residual": max(float(r["relative_residual"]) for r in ok),
            "repeats": len(ok), "failed": len(rows) - len(ok)}


def run_iterations(folder):
    """The run's own mean PPE iterations up to the dump (warm start from the last pressure)."""
    path = folder / "summary.json"
    if not path.exists():
        return None
    solve = json.loads(path.read_text()).get("ppe", {})
    return solve.get("iterations_mean")


def main():
    run, out = Path(sys.argv[1]), Path(sys.argv[2])
    cases = read_cases(run)
    systems = sorted({kind for kind, _ in cases}, key=lambda k: (k.rsplit("_t", 1)[1], k))
    configs = list(dict.fromkeys(config for _, config in cases))
    table = {(kind, c): summarise(cases[(kind, c)]) for kind, c in cases}
    header = (run / "run.txt").read_text().strip()
    lines = ["# PPE solvers on the seed case's own systems", "",
             "Written by `reports/solver_comparison/seed_systems_report.py` from "
             f"`{run.name}` (experiments/solver_comparison/seed_systems.sh). Each system is the PPE of the "
             "first step at or after the dump time (after the release) of the seed-comparison config; each "
             "solver starts from x = 0 and stops at the true ||b - Ax|| / ||b|| <= 1e-8 on one thread. Times "
             "are medians of the repeats, in ms.", "", "```", header, "```", ""]
    for kind in systems:
        model, t = kind.rsplit("_t", 1)
        first = next(table[(kind, c)] for c in configs if (kind, c) in table)
        own = run_iterations(run / kind)
        lines += [f"## {MODELS.get(model, model)}, t = {t} s: {first['n']} unknowns, {first['nnz']} "
                  f"non-zeros ({first['nnz'] / first['n']:.1f} a row)", ""]
        if own is not None:
            lines += [f"The run itself (warm start from the last pressure, solver of its config): "
                      f"{own:.1f} iterations a step on average up to here.", ""]
        lines += ["| solver | iterations | set-up | solve | total | residual |", "|---|---|---|---|---|---|"]
        for c in configs:
            s = table.get((kind, c))
            if s is None:
                continue
            if s["status"] != "ok":
                lines.append(f"| {c} | {s['status']} | | | | |")
                continue
            lines.append(f"| {c} | {s['iterations']} | {s['setup']:.2f} | {s['solve']:.2f} | "
                         f"{s['total']:.2f} | {s['residual']:.1e} |")
        lines.append("")
    lines += ["## EMPS system against the classic one at the same time", "",
              "Iterations of the EMPS grains' system over the classic groups' system (and the total time "
              "ratio), each with the configuration named.", "",
              "| EMPS solver | classic solver | " + " | ".join(
                  f"t = {t} s" for t in sorted({k.rsplit('_t', 1)[1] for k in systems})) + " |",
              "|---|---|" + "---|" * len({k.rsplit('_t', 1)[1] for k in systems})]
    for emps, classic in PAIRS:
        cells = []
        for t in sorted({k.rsplit("_t", 1)[1] for k in systems}):
            a = table.get((f"non_uniform_t{t}", emps))
            b = table.get((f"uniform_group_t{t}", classic))
            if not a or not b or a["status"] != "ok" or b["status"] != "ok":
                cells.append("—")
                continue
            cells.append(f"{a['iterations']} / {b['iterations']} = **{a['iterations'] / b['iterations']:.2f}x** "
                         f"(time {a['total'] / b['total']:.2f}x)")
        lines.append(f"| {emps} | {classic} | " + " | ".join(cells) + " |")
    out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
