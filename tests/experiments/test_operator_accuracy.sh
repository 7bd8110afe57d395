#!/bin/bash
# The operator-accuracy study in short (experiments/operator_accuracy/, reports/operator_accuracy/make_report.py),
# in 2-D (n = 24, 34, 48) and 3-D (n = 20, 24, 28, a cubic box): on the perfect lattice every gradient, divergence
# and Laplacian policy but cmps must show an observed order near 2 on the sin field and be exact to round-off on
# the quadratic; the corrected gradient must converge on the jittered lattice; every policy of each axis must be
# measured; the report must build from the 3-D run folder and name its build and command in every file; a bad
# dimension is refused with exit 2.
# Usage: test_operator_accuracy.sh OPERATOR_ACCURACY SOURCE_DIR
set -euo pipefail
driver=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMP_NUM_THREADS=1

"$driver" --out "$tmp/2d" --resolutions 24,34,48 --jitter 0.1 > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
"$driver" --out "$tmp/3d" --dimension 3 --resolutions 20,24,28 --jitter 0.1 > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; exit 1; }
grep -q "^dimension: 3$" "$tmp/3d/run.txt" || { echo "run.txt does not say dimension 3"; exit 1; }
grep -q "^lattice,uniform/none,gradient,classic,sin,28,[^,]*,21952," "$tmp/3d/errors.csv" ||
  { echo "3-D errors.csv has no row of the 28^3 = 21952-particle lattice"; exit 1; }

/usr/bin/python3 - "$tmp" <<'EOF'
import csv, sys
from pathlib import Path

def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))

failures = []
for dim in ("2d", "3d"):
    fits = read(Path(sys.argv[1]) / dim / "fits.csv")
    lattice = [r for r in fits if r["arrangement"] == "lattice" and r["list"] == "uniform/none"]
    policies = {(r["operator"], r["policy"]) for r in lattice}
    expected = {("gradient", p) for p in ("classic", "directional", "cmps", "corrected", "corrected_minimum")}
    expected |= {("divergence", p) for p in ("classic", "directional")}
    expected |= {("laplacian", p) for p in ("classic", "instantaneous", "inverse_square")}
    if not expected <= policies:
        failures.append(f"{dim}: policies missing: {sorted(expected - policies)}")
    for r in lattice:
        if r["policy"] == "cmps":
            continue
        if r["field"] == "sin" and not 1.85 <= float(r["order_l2"]) <= 2.15:
            failures.append(f"{dim} lattice {r['operator']} {r['policy']} sin: order {r['order_l2']}, expected 2")
        if r["field"] == "quadratic" and r["note"] != "exact to round-off":
            failures.append(f"{dim} lattice {r['operator']} {r['policy']} quadratic: max error {r['max_finest']}")
    cmps = [r for r in lattice if r["policy"] == "cmps" and r["field"] == "sin"]
    if not cmps or float(cmps[0]["l2_finest"]) < 0.5:
        failures.append(f"{dim}: cmps on the lattice is expected to return about zero (relative error near 1)")
    corrected = [r for r in fits if r["arrangement"] == "jitter_0.1" and r["policy"] == "corrected"
                 and r["field"] == "sin"]
    if not corrected or float(corrected[0]["order_l2"]) < 1.0:
        failures.append(f"{dim}: the corrected gradient does not converge on the jittered lattice: {corrected}")
if failures:
    sys.exit("\n".join(failures))
EOF

/usr/bin/python3 "$src/reports/operator_accuracy/make_report.py" "$tmp/3d" "$tmp/report" > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; exit 1; }
build=$(sed -n 's/^build: //p' "$tmp/3d/run.txt")
[ -n "$build" ] || { echo "run.txt names no build"; exit 1; }
for f in table.md errors.csv fits.csv run.txt; do
  grep -qF "$build" "$tmp/report/$f" || { echo "$f does not name the build $build"; exit 1; }
  grep -qF -- "--dimension 3" "$tmp/report/$f" || { echo "$f does not name the command"; exit 1; }
done
grep -q "simple cubic lattice" "$tmp/report/table.md" || { echo "table.md has no cubic-lattice section"; exit 1; }
for f in error_gradient_sin.png error_divergence_quadratic.png error_laplacian_sin.png; do
  [ -s "$tmp/report/$f" ] || { echo "missing $f"; exit 1; }
  grep -aqF "$build" "$tmp/report/$f" || { echo "$f does not name the build $build"; exit 1; }
done

status=0
"$driver" --out "$tmp/bad" --dimension 4 > "$tmp/log" 2>&1 || status=$?
[ "$status" = 2 ] || { echo "--dimension 4: exit $status, expected 2"; exit 1; }
grep -q "dimension" "$tmp/log" || { echo "--dimension 4: the message does not name the option"; exit 1; }
echo "operator accuracy short study: ok"
