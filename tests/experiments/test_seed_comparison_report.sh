#!/bin/bash
# The seed-comparison report pipeline end to end (experiments/seed_comparison/run and reports/seed_comparison/*.py):
# the three models to t = 0.02 s into a temporary folder; summary.csv must have exactly the expected columns and
# one row per model, and the figures and table must be written. Usage: test_seed_comparison_report.sh MPSLAB SOURCE_DIR
set -euo pipefail
mpslab=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$src/experiments/seed_comparison/run" --binary "$mpslab" --end 0.02 --jobs 2 --runs "$tmp/runs" \
  --report "$tmp/report" > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
grep -q "report: $tmp/report" "$tmp/log" || { echo "run did not print where the report is"; cat "$tmp/log"; exit 1; }
expected="model,ensemble,fluid,soil,wall,dummy,groups,soil_mass_per_grain_kg,steps,wall_time_s,us_per_particle_step,ppe_iterations_mean,soil_peak_kinetic_energy,settle_time_s,settle_time_s_iqr,settle_time_5pct_s,soil_centroid_travel_m"
header=$(head -1 "$tmp/report/summary.csv")
[ "$header" = "$expected" ] || { echo "summary.csv header: $header"; exit 1; }
for m in non_uniform uniform_group uniform_group_buoyancy_matched; do
  grep -q "^$m,1," "$tmp/report/summary.csv" || { echo "no row for $m"; cat "$tmp/report/summary.csv"; exit 1; }
done
for f in table.md claims.md runs.csv snapshots.png soil_energy.png kaplan_meier.png; do
  [ -s "$tmp/report/$f" ] || { echo "missing $f"; exit 1; }
done
echo "seed comparison report pipeline: ok"
