#!/bin/bash
# Two builds of mpslab on one case, interleaved (A, B, A, B, ...), so that both meet every speed level of a
# shared host: timing.us_per_particle_step of each run, both medians, in how many rounds B was the faster, and
# whether the two builds wrote the same time series (a change that claims bit-identity must).
#
#   experiments/benchmarks/compare.sh MPSLAB_A MPSLAB_B [CONFIG]        (CONFIG: the textbook dam break)
#   COMPARE_ROUNDS=8 COMPARE_THREADS=2 COMPARE_OUT=/tmp/mpslab_compare experiments/benchmarks/compare.sh A B
#   extra --set options after CONFIG go to every run: ... CONFIG --set time.end=0.1
#
# Copy each binary out of its build folder first (cp build/mpslab /tmp/mpslab_a): a rebuild replaces it. Rounds
# default to 8, threads to 2. A failed run is reported and left out of the medians.
set -euo pipefail
# A short OpenMP spin at barriers unless the caller chose (experiments/src/openmp_wait.hpp).
[[ -n ${OMP_WAIT_POLICY:-} || -n ${GOMP_SPINCOUNT:-} ]] || export GOMP_SPINCOUNT=1000

usage() {
  echo "usage: compare.sh MPSLAB_A MPSLAB_B [CONFIG [--set KEY=VALUE ...]]" >&2
  exit 2
}
[[ $# -ge 2 ]] || usage
A=$1 B=$2
shift 2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
CONFIG=${1:-$ROOT/experiments/textbook_dam_break/textbook_dam_break.toml}
[[ $# -ge 1 ]] && shift
for bin in "$A" "$B"; do
  [[ -x $bin ]] || { echo "compare.sh: $bin is not an executable mpslab binary" >&2; exit 2; }
done
[[ -f $CONFIG ]] || { echo "compare.sh: config $CONFIG not found" >&2; exit 2; }
ROUNDS=${COMPARE_ROUNDS:-8}
THREADS=${COMPARE_THREADS:-2}
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || { echo "compare.sh: COMPARE_ROUNDS=$ROUNDS, expected a positive integer" >&2; exit 2; }
[[ $THREADS =~ ^[1-9][0-9]*$ ]] || { echo "compare.sh: COMPARE_THREADS=$THREADS, expected a positive integer" >&2; exit 2; }
OUT=${COMPARE_OUT:-/tmp/mpslab_compare}
rm -rf "${OUT:?}"
mkdir -p "$OUT"

echo "# compare.sh: $(date -u +%Y-%m-%dT%H:%MZ), $ROUNDS rounds, $THREADS threads, $(basename "$CONFIG") $*"
echo "# A = $A, B = $B; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for k in $(seq 1 "$ROUNDS"); do
  for side in A B; do
    bin=$A
    [[ $side == B ]] && bin=$B
    folder="$OUT/${side}_$k"
    OMP_NUM_THREADS=$THREADS "$bin" run "$CONFIG" "$@" --out "$folder" --set output.progress=false \
      >"$folder.log" 2>&1 || echo "# round $k: $side failed (see $folder.log)"
  done
done
echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)"

/usr/bin/python3 - "$OUT" "$ROUNDS" <<'EOF'
import json, statistics, sys
from pathlib import Path
out, rounds = Path(sys.argv[1]), int(sys.argv[2])

def us(side, k):
    try:
        return json.loads((out / f"{side}_{k}" / "summary.json").read_text())["timing"]["us_per_particle_step"]
    except (OSError, ValueError, KeyError):
        return None

print("| round | A us/particle-step | B us/particle-step | B / A |")
print("|---|---|---|---|")
pairs = []
for k in range(1, rounds + 1):
    a, b = us("A", k), us("B", k)
    if a is None or b is None:
        print(f"| {k} | {a or 'failed'} | {b or 'failed'} | - |")
        continue
    pairs.append((a, b))
    print(f"| {k} | {a:.3f} | {b:.3f} | {b / a:.3f} |")
if pairs:
    ma, mb = statistics.median(p[0] for p in pairs), statistics.median(p[1] for p in pairs)
    faster = sum(b < a for a, b in pairs)
    print(f"\nmedians: A {ma:.3f}, B {mb:.3f} us (B / A {mb / ma:.3f}); B faster in {faster} of {len(pairs)} rounds")
series = [out / f"{side}_1" / "timeseries.csv" for side in "AB"]
if all(p.is_file() for p in series):
    same = series[0].read_bytes() == series[1].read_bytes()
    print("time series of round 1: " + ("identical byte for byte" if same else "DIFFERENT"))
EOF
