#!/usr/bin/env bash
# experiments/benchmarks/compare.sh on a 20-step textbook case: the same binary twice gives a row per round,
# both medians and identical time series; a B that changes a policy (a wrapper adding --set) is reported as
# DIFFERENT; a missing binary, a bad round count or a missing config exit with 2 and say what was expected.
set -u
mpslab=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=2 COMPARE_OUT=$work/out COMPARE_ROUNDS=2
compare=$src/experiments/benchmarks/compare.sh
short=(--set time.end=0.004 --set output.timeseries_interval=0.001 --set "output.snapshot_times=[]")
fail=0
check() { if eval "$1"; then echo "ok: $2"; else echo "FAILED: $2"; fail=1; fi; }

bash "$compare" "$mpslab" "$mpslab" "$src/experiments/textbook_dam_break/textbook_dam_break.toml" "${short[@]}" \
  >"$work/same.txt" 2>&1
check '[ $? -eq 0 ]' "the same binary twice: exit 0"
check 'grep -q "^| 2 | [0-9.]* | [0-9.]* | [0-9.]* |$" "$work/same.txt"' "a row for each round"
check 'grep -q "^medians: A [0-9.]*, B [0-9.]* us (B / A [0-9.]*); B faster in [0-2] of 2 rounds$" "$work/same.txt"' \
  "the medians and the count of faster rounds"
check 'grep -q "identical byte for byte" "$work/same.txt"' "the same binary writes the same time series"

printf '#!/bin/bash\nexec "%s" "$@" --set policies.beta=0.9\n' "$mpslab" >"$work/other_beta"
chmod +x "$work/other_beta"
COMPARE_ROUNDS=1 bash "$compare" "$mpslab" "$work/other_beta" "$src/experiments/textbook_dam_break/textbook_dam_break.toml" \
  "${short[@]}" >"$work/other.txt" 2>&1
check 'grep -q "time series of round 1: DIFFERENT" "$work/other.txt"' "a changed surface threshold is reported as DIFFERENT"

bash "$compare" "$mpslab" "$work/missing" >"$work/bad1.txt" 2>&1
check '[ $? -eq 2 ] && grep -q "missing is not an executable mpslab binary" "$work/bad1.txt"' "a missing binary: exit 2"
COMPARE_ROUNDS=zero bash "$compare" "$mpslab" "$mpslab" >"$work/bad2.txt" 2>&1
check '[ $? -eq 2 ] && grep -q "COMPARE_ROUNDS=zero, expected a positive integer" "$work/bad2.txt"' "a bad round count: exit 2"
bash "$compare" "$mpslab" "$mpslab" "$work/none.toml" >"$work/bad3.txt" 2>&1
check '[ $? -eq 2 ] && grep -q "none.toml not found" "$work/bad3.txt"' "a missing config: exit 2"
bash "$compare" "$mpslab" >"$work/bad4.txt" 2>&1
check '[ $? -eq 2 ] && grep -q "^usage: compare.sh" "$work/bad4.txt"' "one binary only: the usage, exit 2"
exit $fail
