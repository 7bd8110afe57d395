#!/usr/bin/python3
"""Dam-break policy sweep against every metric, best and worst set per metric, and which metric tells the broken
`cmps` gradient (about zero on smooth fields, reports/operator_accuracy/) from the consistent ones.

Fed by experiments/dam_break/policies.sweep.toml (`mpslab sweep ... --out runs/dam_break_policies`). Reads run
folders only (summary.json, resolved.toml), plus the hydrostatic tank for the sets measured there: the tables
reports/hydrostatic/constraints.md and gradient_directional.md, and run folders of hydrostatic.toml given with
--hydrostatic (experiments/dam_break/hydrostatic_gradients.sweep.toml: the cmps gradient), matched on constraint,
its source parameters, gradient and Laplacian (that tank has one particle size, so its number_density runs stand
for area as well).

    reports/dam_break/discrimination.py RUN_FOLDER... [--hydrostatic RUN_FOLDER...] [--out FILE]
"""
import argparse
import json
import math
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
HYDRO = os.path.join(HERE, "..", "hydrostatic")
AXES = ["constraint", "gradient", "laplacian", "free_surface"]
# (label, how to read it from a run); a lower |value| is better
METRICS = [
    ("shifted front error", lambda v: v.get("martin_moyce_shifted_rms_rel_error")),
    ("front speed error", lambda v: v.get("martin_moyce_front_speed_rel_error")),
    ("residual height error", lambda v: v.get("martin_moyce_residual_rms_rel_error")),
    ("volume drift", lambda v: v.get("volume_drift")),
    ("isolated fluid, max", lambda v: v.get("isolated_fluid_fraction_max")),
    ("isolated fluid, mean", lambda v: v.get("isolated_fluid_fraction_mean")),
    ("hydrostatic mean error", lambda v: v.get("hydrostatic_mean")),
    ("hydrostatic std", lambda v: v.get("hydrostatic_std")),
]
SIGNED = {"front speed error", "volume drift", "hydrostatic mean error"}


def source_of(text, constraint):
    par = {k: float(x) for k, x in re.findall(r"^(\w+)\s*=\s*([-+0-9.eE]+)\s*$", text, re.M)}
    prefix = {"density": "density", "mixed": "mixed"}.get(constraint)
    return "gamma %g, alpha %g 1/Pa" % (par[prefix + "_gamma"], par[prefix + "_compressibility"]) if prefix else "-"


def hydrostatic_rows():
    """(constraint, source, gradient, laplacian) -> (mean error, std, report file) from the hydrostatic tables."""
    out = {}
    for name, gradient in [("constraints.md", "classic"), ("gradient_directional.md", "directional")]:
        path = os.path.join(HYDRO, name)
        if not os.path.exists(path):
            continue
        header = None
        for line in open(path):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if line.startswith("| constraint"):
                header = cells
            elif header and line.startswith("|") and not line.startswith("|---") and len(cells) == len(header):
                row = dict(zip(header, cells))
                key = (row["constraint"], row["source parameters"], row.get("gradient", gradient),
                       row.get("Laplacian", "classic"))
                pct = lambda s: float(s.replace("%", "").strip()) / 100  # noqa: E731
                out[key] = (pct(row["mean error"]), pct(row["std"]), name)
    return out


def hydrostatic_runs(folders):
    out = {}
    for folder in folders:
        if not os.path.exists(os.path.join(folder, "summary.json")):
            continue
        s = json.load(open(os.path.join(folder, "summary.json")))
        p, v = s.get("policies", {}), s.get("validation", {})
        source = source_of(open(os.path.join(folder, "resolved.toml")).read(), p.get("constraint"))
        key = (p.get("constraint"), source, p.get("gradient"), p.get("laplacian"))
        where = "run folders %s" % os.path.dirname(os.path.normpath(folder))
        if s.get("status") == "completed" and "hydrostatic_mean_rel_error" in v:
            out[key] = (v["hydrostatic_mean_rel_error"], v["hydrostatic_std_rel"], where)
        elif s.get("status") == "failed":  # a tank that cannot stand: worse than any figure
            out[key] = (math.inf, math.inf, where)
    return out


def read_run(folder, hydro):
    s = json.load(open(os.path.join(folder, "summary.json")))
    p, v = s.get("policies", {}), dict(s.get("validation", {}))
    source = source_of(open(os.path.join(folder, "resolved.toml")).read(), p.get("constraint"))
    h = hydro.get((p.get("constraint"), source, p.get("gradient"), p.get("laplacian")))
    if h and p.get("surface_pressure", "particle") == "particle":
        v["hydrostatic_mean"], v["hydrostatic_std"], v["hydrostatic_report"] = h
    return {"axes": [p.get(a, "?") for a in AXES], "source": source, "status": s.get("status", "?"),
            "build": s.get("build", {}).get("git_revision", "?"),
            "values": [f(v) if s.get("status") == "completed" else None for _, f in METRICS],
            "hydro_report": v.get("hydrostatic_report")}


def number(x):
    return isinstance(x, (int, float)) and not (isinstance(x, float) and math.isnan(x))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--hydrostatic", nargs="*", default=[], help="run folders of hydrostatic.toml")
    parser.add_argument("--out", default=os.path.join(HERE, "discrimination.md"))
    args = parser.parse_args()
    hydro = hydrostatic_rows()
    hydro.update(hydrostatic_runs(args.hydrostatic))
    runs = sorted((read_run(f, hydro) for f in args.runs if os.path.exists(os.path.join(f, "summary.json"))),
                  key=lambda r: r["axes"])
    # Best and worst |value| per metric over the completed runs (ties marked alike).
    marks = [[""] * len(METRICS) for _ in runs]
    for m in range(len(METRICS)):
        vals = [abs(r["values"][m]) for r in runs if number(r["values"][m])]
        if len(vals) < 2:
            continue
        for i, r in enumerate(runs):
            x = r["values"][m]
            if number(x):
                marks[i][m] = " **best**" if abs(x) == min(vals) else " **worst**" if abs(x) == max(vals) else ""
    def fmt(x, label):
        digits = 2 if label.startswith("isolated") else 1
        if x == math.inf:
            return "failed"
        return ("%+.*f %%" if label in SIGNED else "%.*f %%") % (digits, 100 * x) if number(x) else "-"

    builds = sorted({r["build"] for r in runs})
    measured = sorted({r["hydro_report"] for r in runs if r["hydro_report"]})
    lines = ["# Dam break: which metric discriminates", "",
             "%d runs of experiments/dam_break/policies.sweep.toml (l0 = a/20, dt_max 2.5e-4 s, eigen_bicgstab_ilut),"
             " %d completed; build %s. Shifted front: rms relative error of Z(T) on 0.84 <= T <= 3.33 at the best"
             " |dT| <= 0.3; front speed: least-squares dZ/dT over 1.8 <= T <= 3.3 against the same fit of Martin &"
             " Moyce (signed); residual height: rms relative error of H(tau) on 0.56 <= tau <= 2.45, no shift; volume"
             " drift: mean n/n0 - 1 over interior fluid at the end; isolated fluid: fraction of fluid with no fluid"
             " within re_n l0, largest and mean over the time series. Hydrostatic mean error and std: the hydrostatic"
             " tank (l0 = 5 mm, 3 s, dt 2e-4 s, eigen_cg_ic) from %s, only for the sets measured there"
             " (the classic Laplacian with the classic gradient and every constraint, the directional gradient with"
             " divergence and mixed, the cmps gradient where run); '-' elsewhere. Best and worst: the smallest and largest |value| over the runs (for one"
             " particle size `area` is the `number_density` test, so runs come in identical pairs)." % (
                 len(runs), sum(r["status"] == "completed" for r in runs), ", ".join(builds),
                 " and ".join(("reports/hydrostatic/" + m) if m.endswith(".md") else m for m in measured)
                 or "(none found)"), "",
             "| " + " | ".join(AXES + [label for label, _ in METRICS]) + " | status |",
             "|" + "---|" * (len(AXES) + len(METRICS) + 1)]
    for r, mk in zip(runs, marks):
        lines.append("| " + " | ".join(r["axes"] + [fmt(x, label) + k for x, k, (label, _) in zip(r["values"], mk, METRICS)]) +
                     " | %s |" % r["status"])
    # Separation of the broken gradient: unpaired ranges and paired with classic (same other axes).
    lines += ["", "## The cmps gradient against the consistent gradients", "",
              "Ranges of |value| over the completed runs; paired: runs where cmps is worse than the classic gradient"
              " with the same constraint, Laplacian and free-surface test. Separated: every cmps run worse than"
              " every run with another gradient.", "",
              "| metric | other gradients | cmps | cmps worse than classic, paired | separated |",
              "|---|---|---|---|---|"]
    by_axes = {tuple(r["axes"]): r for r in runs}
    for m, (label, _) in enumerate(METRICS):
        ok = [abs(r["values"][m]) for r in runs if r["axes"][1] != "cmps" and number(r["values"][m])]
        bad = [abs(r["values"][m]) for r in runs if r["axes"][1] == "cmps" and number(r["values"][m])]
        pairs = []
        for r in runs:
            if r["axes"][1] == "cmps" and number(r["values"][m]):
                c = by_axes.get((r["axes"][0], "classic", r["axes"][2], r["axes"][3]))
                if c and number(c["values"][m]):
                    pairs.append(abs(r["values"][m]) > abs(c["values"][m]))
        def rng(xs):
            if not xs:
                return "-"
            finite = [x for x in xs if x != math.inf]
            text = "%.2f-%.2f %%" % (100 * min(finite), 100 * max(finite)) if finite else ""
            failed = len(xs) - len(finite)
            return text + (" (and %d failed)" % failed if finite and failed else "failed (%d)" % failed if failed else "")

        lines.append("| %s | %s | %s | %s | %s |" % (
            label, rng(ok), rng(bad), "%d of %d" % (sum(pairs), len(pairs)) if pairs else "-",
            ("yes" if min(bad) > max(ok) else "no") if ok and bad else "-"))
    open(args.out, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
