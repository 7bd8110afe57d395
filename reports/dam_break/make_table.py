#!/usr/bin/python3
"""Dam-break policy sweep: one markdown row per run (Martin & Moyce errors, best shift, drifts, cost, status).

Fed by experiments/dam_break/policies.sweep.toml (`mpslab sweep ... --out runs/dam_break_policies`), or any run
folders of dam_break.toml. Reads only run folders: summary.json (policies, validation, status, build, timing).
Failed runs get a row with their failure reason. Rows are sorted by the unshifted error (failed runs last).

    reports/dam_break/make_table.py RUN_FOLDER... [--out reports/dam_break/policies.md] [--title TEXT] [--run-column]
"""
import argparse
import json
import math
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
AXES = ["constraint", "gradient", "laplacian", "free_surface"]
SETTINGS = ["l0", "dt_max", "courant", "density_gamma"]  # from resolved.toml
# "threads" is summary.json timing.threads


def cell(x, digits=3, percent=False):
    if not isinstance(x, (int, float)) or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return ("%.1f %%" % (100 * x)) if percent else ("%.*f" % (digits, x))


def settings(folder):
    text = open(os.path.join(folder, "resolved.toml")).read()
    out = []
    for key in SETTINGS:
        m = re.search(r"^%s\s*=\s*([-+0-9.eE]+)" % key, text, re.M)
        out.append("%.3g" % float(m.group(1)) if m else "-")
    return out


def row_of(folder, with_run):
    s = json.load(open(os.path.join(folder, "summary.json")))
    p, v = s.get("policies", {}), s.get("validation", {})
    status = s.get("status", "?")
    reason = s.get("reason") or s.get("failure") or ""
    return {
        "key": (status != "completed", v.get("martin_moyce_rms_rel_error", math.inf)),
        "build": s.get("build", {}).get("git_revision", "?"),
        "cells": [os.path.basename(os.path.normpath(folder)).replace(",", ", ")] * with_run + [p.get(a, "?") for a in AXES] +
        [p.get("collision", "?")] + settings(folder) + [str(s.get("timing", {}).get("threads", "-"))] + [
            cell(v.get("martin_moyce_rms_rel_error"), percent=True),
            cell(v.get("martin_moyce_best_shift"), 3),
            cell(v.get("martin_moyce_shifted_rms_rel_error"), percent=True),
            cell(v.get("martin_moyce_front_speed_rel_error"), percent=True),
            cell(v.get("martin_moyce_residual_rms_rel_error"), percent=True),
            cell(v.get("volume_drift"), percent=True),
            cell(v.get("area_drift"), percent=True),
            "%.2g" % s.get("dt", {}).get("min", math.nan),
            cell(s.get("timing", {}).get("us_per_particle_step"), 1),
            status + (": " + reason.replace("|", "/") if reason else ""),
        ],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", default=os.path.join(HERE, "policies.md"))
    parser.add_argument("--title", default="Dam break, every policy combination")
    parser.add_argument("--run-column", action="store_true", help="first column: the run folder's name")
    args = parser.parse_args()
    rows = sorted((row_of(f, args.run_column) for f in args.runs if os.path.exists(os.path.join(f, "summary.json"))),
                  key=lambda r: r["key"])
    builds = sorted({r["build"] for r in rows})
    done = sum(r["cells"][-1] == "completed" for r in rows)
    lines = ["# %s" % args.title, "",
             "%d runs, %d completed, %d failed; build %s. Errors: rms of the relative front error on"
             " 0.84 <= T <= 3.33 against Martin & Moyce (1952); shift: the best dT within |dT| <= 0.3"
             " (negative: the computed front leads); front speed: least-squares dZ/dT over 1.8 <= T <= 3.3 against the"
             " same fit of the data (signed); residual height: rms relative error of H(tau) on 0.56 <= tau <= 2.45,"
             " no shift; volume drift: mean n/n0 - 1 over interior fluid at the"
             " end; area drift: alpha-shape area against the initial one; smallest dt: the smallest step the Courant"
             " limit took (the fastest particle then moved at courant l0 / dt)." % (
                 len(rows), done, len(rows) - done, ", ".join(builds)), "",
             "| " + "run | " * args.run_column + " | ".join(AXES + ["collision"] + SETTINGS + ["threads"]) + " | rms error | best shift dT | error at best shift"
             " | front speed error | residual height error | volume drift"
             " | area drift | smallest dt | us/particle-step | status |",
             "|" + "---|" * (len(AXES) + len(SETTINGS) + 12 + args.run_column)]
    lines += ["| " + " | ".join(r["cells"]) + " |" for r in rows]
    open(args.out, "w").write("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
