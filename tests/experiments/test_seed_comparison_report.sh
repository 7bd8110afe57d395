#!/bin/bash
# The seed-comparison report pipeline end to end (experiments/seed_comparison/run and reports/seed_comparison/*.py):
# the quick design's three cells to t = 0.02 s into a temporary folder; summary.csv must have the expected columns and
# one row per cell with its factors, every report file must be written, and a second call must run nothing again.
# Usage: test_seed_comparison_report.sh MPSLAB SOURCE_DIR
set -euo pipefail
mpslab=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {
  "$src/experiments/seed_comparison/run" --binary "$mpslab" --ensemble 1 --end 0.02 --jobs 2 --runs "$tmp/runs" \
    --report "$tmp/report" "$@" > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
}
run
grep -q "report: $tmp/report" "$tmp/log" || { echo "run did not print where the report is"; cat "$tmp/log"; exit 1; }
expected="soil_model,water_model,group_density,cell,seed_cell,runs,failed,settle_time_median_s,settle_time_iqr_s,censored,settle_time_abs_median_s,settle_time_abs_iqr_s,censored_abs,peak_kinetic_energy_median,centroid_travel_median_m,wall_time_per_run_s,us_per_particle_step,ppe_iterations_mean,particles,fluid,soil,groups,steps,mass_per_body_kg,release_kinetic_energy_max,build"
header=$(head -1 "$tmp/report/summary.csv")
[ "$header" = "$expected" ] || { echo "summary.csv header: $header"; exit 1; }
for row in "grains,emps,,grains_emps,yes,1,0," "groups,seed,mass_matched,groups_seed_mass_matched,yes,1,0," \
           "groups,emps,mass_matched,groups_emps_mass_matched,,1,0,"; do
  grep -q "^$row" "$tmp/report/summary.csv" || { echo "no row $row"; cat "$tmp/report/summary.csv"; exit 1; }
done
for f in README.md table.md claims.md factorial.md runs.csv snapshots_seed_pair.png snapshots_same_water.png \
         soil_energy.png kaplan_meier.png cost.png; do
  [ -s "$tmp/report/$f" ] || { echo "missing $f"; exit 1; }
done
grep -q "Build of the runs: \`" "$tmp/report/README.md" || { echo "README.md names no build"; exit 1; }
run
grep -q "running" "$tmp/log" && { echo "a second call ran again:"; cat "$tmp/log"; exit 1; }
"$src/experiments/seed_comparison/run" --binary "$mpslab" --cells no_such_cell > "$tmp/log" 2>&1 && exit 1
grep -q "unknown cell no_such_cell" "$tmp/log" || { echo "bad cell not named"; cat "$tmp/log"; exit 1; }
echo "seed comparison report pipeline: ok"
