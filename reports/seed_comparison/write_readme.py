#!/usr/bin/python3
# Fed by experiments/seed_comparison/run: reads the run folders of one case and writes README.md, the report's front
# page: the design and its cost, and for each of Toyota & Kobayashi's three claims the verdict in every pair of cells
# with its effect, interval and p-value (claims.py), and where the seed's two cells sit in the design (table.md).
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from claims import claim_results  # noqa: E402
from make_table import cell_row  # noqa: E402
from run_figures import case_end, fmt, header, open_case  # noqa: E402
from runs_common import cell_label  # noqa: E402

CLAIMS = [("Groups settle sooner", "groups settle sooner"), ("Grains move more smoothly", "grains move more smoothly"),
          ("Grains are cheaper per run", "grains are cheaper per run")]


def main():
    runs_dir, case, cells, out = open_case("write_readme")
    end = case_end(runs_dir)
    total = sum(len(rs) for _, _, rs in cells)
    failed = sum(not r["ok"] for _, _, rs in cells for r in rs)
    core_seconds = sum(r["wall_time_s"] for _, _, rs in cells for r in rs if r["wall_time_s"] == r["wall_time_s"])
    lines = header(case, cells, "Toyota & Kobayashi's comparison, measured") + [
        "", "%d cells, %d runs to %g s (%d failed, counted in every table), %.1f core-hours of simulation: about "
        "%.1f h on two cores with two runs at a time." % (len(cells), total, end, failed, core_seconds / 3600,
                                                          core_seconds / 3600 / max(1, case.get("jobs", 2))),
        "", "Files: `table.md` and `summary.csv` (every cell), `runs.csv` (every run), `claims.md` (the claims' "
        "statistics), `factorial.md` (which factor moves each metric), `snapshots_seed_pair.png`, "
        "`snapshots_same_water.png`, `soil_energy.png`, `kaplan_meier.png`, `cost.png`."]
    results = claim_results(case, cells, end)
    lines += ["", "## Verdicts", "", "| claim | the seed's pair | the same-water pair | the other pairs: supported / "
              "contradicted / not resolved / not measured |", "|---|---|---|---|"]
    for heading, key in CLAIMS:
        by_pair, others = {}, []
        for title, _, _, rows in results:
            verdicts = [v for c, _, _, _, _, v in rows if c.startswith(key)]
            if title in ("the seed's pair", "the same-water pair"):
                by_pair[title] = ", ".join(verdicts)
            else:
                others += verdicts
        counts = [sum(v.startswith(w) for v in others) for w in ("supported", "contradicted", "not resolved",
                                                                  "not measured")]
        lines.append("| %s | %s | %s | %s |" % (heading, by_pair.get("the seed's pair", "-"),
                                              by_pair.get("the same-water pair", "-"),
                                              " / ".join(str(c) for c in counts)))
    lines += ["", "Settle times at two thresholds (1 % of the run's own peak, then 1e-3 J/m): two verdicts a pair."]
    for heading, key in CLAIMS:
        lines += ["", "## %s" % heading, "", "| pair | measure | effect [95 % interval] | p | verdict |",
                  "|---|---|---|---|---|"]
        for title, g_name, h_name, rows in results:
            for claim, e, lo, hi, p, v in rows:
                if claim.startswith(key):
                    measure = claim.split(": ", 1)[1] if ": " in claim else claim
                    if "(" in claim.split(":")[0]:
                        measure = claim.split("(")[1].split(")")[0] + ": " + measure
                    lines.append("| %s (%s vs %s) | %s | %s [%s, %s] | %s | **%s** |" % (
                        title, g_name, h_name, measure, fmt(e), fmt(lo), fmt(hi), fmt(p, 2), v))
    rows = {r["cell"]: r for r in (cell_row(n, c, rs, set(case.get("seed_pair", []))) for n, c, rs in cells)}
    seed = [c for c in case.get("seed_pair", []) if c in rows]
    if seed:
        lines += ["", "## The seed's two cells in the design", ""]
        for name in seed:
            r = rows[name]
            lines.append("- %s: settle time (1 %%) KM median %s s, %d of %d censored; peak soil energy %s J/m; "
                         "centroid travel %s m; %s s per run." % (
                             cell_label(name, r), "not reached" if r["settle_time_median_s"] == float("inf") else
                             fmt(r["settle_time_median_s"]), r["censored"], r["runs"],
                             fmt(r["peak_kinetic_energy_median"]), fmt(r["centroid_travel_median_m"]),
                             fmt(r["wall_time_per_run_s"])))
        lines += ["", "The other cells, and the effect of each factor with its interval: `table.md`, `factorial.md`."]
    lines += ["", "A claim is supported when its whole 95 % bootstrap interval lies on the claim's side and the "
              "permutation test gives p < 0.05, contradicted when both lie on the other side, not resolved otherwise."]
    (out / "README.md").write_text("\n".join(lines) + "\n")
    print("wrote %s" % (out / "README.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
