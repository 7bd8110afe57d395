#!/bin/sh
# The operator-accuracy study, end to end: build the driver, run it into a run folder, make the report.
#   sh experiments/operator_accuracy/run.sh [BUILD_DIR] [DIMENSION]
# (default build dir: build; dimension 2, report in reports/operator_accuracy/; dimension 3, report in
# reports/operator_accuracy/3d/)
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
dimension=${2:-2}
cmake -S "$root" -B "$build" > /dev/null
cmake --build "$build" --target operator_accuracy -j2
case "$dimension" in
2)
  run="$root/runs/operator_accuracy-$(date -u +%Y%m%dT%H%M%SZ)"
  report="$root/reports/operator_accuracy"
  resolutions=24,34,48,68,96,136,192,272
  ;;
3)
  run="$root/runs/operator_accuracy-3d-$(date -u +%Y%m%dT%H%M%SZ)"
  report="$root/reports/operator_accuracy/3d"
  resolutions=20,24,28,34,40,48,57,66
  ;;
*)
  echo "run.sh: DIMENSION must be 2 or 3, got $dimension" >&2
  exit 2
  ;;
esac
"$build/operator_accuracy" --out "$run" --dimension "$dimension" --resolutions "$resolutions" \
  --jitter 0.1,0.2,0.3 --seed 12345 --re-n 2.1 --re-lap 3.1 --grain-ratio 5
/usr/bin/python3 "$root/reports/operator_accuracy/make_report.py" "$run" "$report"
echo "run folder: $run; report: $report/table.md"
