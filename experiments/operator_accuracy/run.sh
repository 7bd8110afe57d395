#!/bin/sh
# The operator-accuracy study, end to end: build the driver, run it into a run folder, make the report.
#   sh experiments/operator_accuracy/run.sh [BUILD_DIR]      (default build dir: build)
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
cmake -S "$root" -B "$build" > /dev/null
cmake --build "$build" --target operator_accuracy -j2
run="$root/runs/operator_accuracy-$(date -u +%Y%m%dT%H%M%SZ)"
"$build/operator_accuracy" --out "$run" --resolutions 24,34,48,68,96,136,192,272 --jitter 0.1,0.2,0.3 \
  --seed 12345 --re-n 2.1 --re-lap 3.1 --grain-ratio 5
/usr/bin/python3 "$root/reports/operator_accuracy/make_report.py" "$run" "$root/reports/operator_accuracy"
echo "run folder: $run; report: $root/reports/operator_accuracy/table.md"
