#!/usr/bin/python3
# Fed by experiments/seed_comparison/run --design fine or half_dt: reads the run folders of that case and of the full
# design's case beside it (<runs>/../full_end<T>/, or --base) and writes convergence.md: for the seed's pair and the
# same-water pair, each claim's effect, interval, p and verdict at the base resolution and in this case, and whether
# the conclusion survives; and per cell the base and refined medians of the settle time, the peak soil energy and the
# centroid travel. A conclusion survives when the refined effect has the base effect's sign and its 95 % interval
# holds the base effect (or, for a verdict of "not resolved" at the base, when the refined interval holds no effect).
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from claims import claim_results  # noqa: E402
from ensemble_statistics import km_median  # noqa: E402
from run_figures import case_end, case_figures, fmt, header, median_of  # noqa: E402
from runs_common import case_description, cell_label  # noqa: E402

WHAT = {"fine": "l0 = 2.5 mm (grains of 10 l0, groups of 73 members)", "half_dt": "half the time step"}


def survives(base, refined):
    _, e0, lo0, hi0, _, v0 = base
    _, e1, lo1, hi1, _, _ = refined
    if not all(np.isfinite([e0, e1, lo1, hi1])):
        return "not measured"
    unit = 1.0 if "grains / groups" in base[0] else 0.0  # no effect: the cost claim is a ratio
    if v0 == "not resolved":
        return "yes" if lo1 <= unit <= hi1 else "no"
    same_sign = (e0 - unit) * (e1 - unit) > 0
    return "yes" if same_sign and lo1 <= e0 <= hi1 else ("sign only" if same_sign else "no")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--base", default=None, help="the full design's case folder (default: full_end<T> beside --runs)")
    a = ap.parse_args()
    case = case_description(a.runs)
    design = case.get("design", "")
    if design not in WHAT:
        return 0  # only the convergence designs have a base to compare with
    end = case_end(a.runs)
    base_dir = Path(a.base) if a.base else Path(a.runs).parent / ("full_end%s" % ("%g" % end).replace(".", "p"))
    cells = case_figures(a.runs)
    base_cells = [c for c in case_figures(base_dir) if c[0] in {n for n, _, _ in cells}]
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    lines = header(case, cells, "Convergence of the comparison: %s" % WHAT[design])
    if not base_cells:
        lines += ["", "No runs of the full design in %s to compare with." % base_dir]
        (out / "convergence.md").write_text("\n".join(lines) + "\n")
        return 0
    base_case = case_description(base_dir)
    lines += ["", "Base: case `%s`, build %s, N = %s per cell." % (
        base_case.get("case", base_dir.name), ", ".join(sorted({r["build"] for _, _, rs in base_cells for r in rs})),
        ", ".join(str(len(rs)) for _, _, rs in base_cells)), ""]
    base_results = {(g, h): rows for _, g, h, rows in claim_results(base_case, base_cells, end)}
    lines += ["| pair | claim | base: effect [interval], verdict | %s: effect [interval], verdict | survives |" %
              design, "|---|---|---|---|---|"]
    for title, g, h, rows in claim_results(case, cells, end):
        if title not in ("the seed's pair", "the same-water pair") or (g, h) not in base_results:
            continue
        for b, r in zip(base_results[(g, h)], rows):
            lines.append("| %s | %s | %s [%s, %s], %s | %s [%s, %s], %s | %s |" % (
                title, r[0], fmt(b[1]), fmt(b[2]), fmt(b[3]), b[5], fmt(r[1]), fmt(r[2]), fmt(r[3]), r[5],
                survives(b, r)))
    lines += ["", "| cell | runs (failed), base / %s | settle time 1 %%, KM median s | peak soil energy, median J/m | "
              "centroid travel, median m | us per particle-step |" % design, "|---|---|---|---|---|---|"]
    base_by_name = {n: rs for n, _, rs in base_cells}
    for name, cell, rs in cells:
        b = base_by_name.get(name, [])

        def km(runs):
            x = km_median([r["relative"][0] for r in runs], [r["relative"][1] for r in runs]) if runs else np.nan
            return "not reached" if np.isinf(x) else fmt(x)
        lines.append("| %s | %d (%d) / %d (%d) | %s / %s | %s / %s | %s / %s | %s / %s |" % (
            cell_label(name, cell), len(b), sum(not r["ok"] for r in b), len(rs), sum(not r["ok"] for r in rs),
            km(b), km(rs), *(fmt(median_of(x, k)) for k in ("peak_kinetic_energy",) for x in (b, rs)),
            *(fmt(median_of(x, k)) for k in ("centroid_travel_m",) for x in (b, rs)),
            *(fmt(median_of(x, k)) for k in ("us_per_particle_step",) for x in (b, rs))))
    lines += ["", "Survives: yes when the refined effect has the base effect's sign and its 95 % interval holds the "
              "base effect; \"sign only\" when the sign agrees but the interval does not hold it; for a claim not "
              "resolved at the base, yes when the refined interval holds no effect. The refined case has a small N, "
              "so its intervals are wide: a \"yes\" says the refinement does not contradict the base, not that it "
              "confirms it."]
    (out / "convergence.md").write_text("\n".join(lines) + "\n")
    print("wrote %s" % (out / "convergence.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
