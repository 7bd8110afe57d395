#!/usr/bin/env bash
# The command line as a user meets it: exit codes 0 / 2 / 3, messages naming file, line and key, nothing written
# for bad input, --version, list, operators (devices, failed writes).
set -u
mpslab=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect() { # expect CODE PATTERN -- command...
  local code=$1 pattern=$2; shift 3
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -q -- "$pattern" <<<"$out"; then
    echo "FAILED: $* -> exit $rc (expected $code), output:"; echo "$out"; fail=1
  else
    echo "ok: $* -> $rc"
  fi
}
expect 0 "mpslab 0" -- "$mpslab" --version
expect 0 "length_ratio" -- "$mpslab" list
expect 0 "eigen_cg_ic" -- "$mpslab" list
expect 2 "no such config file" -- "$mpslab" run "$work/missing.toml"
expect 2 "expected a config file, got a directory" -- "$mpslab" run "$work"
printf '[geometry]\ntank_width = 0.6\ntank_height = 0.4\n[particles]\nl0 = -1\n[time]\nend = 1\n' >"$work/bad.toml"
expect 2 "bad.toml:5: key 'particles.l0'" -- "$mpslab" run "$work/bad.toml" --out "$work/out"
[ -e "$work/out" ] && { echo "FAILED: a run folder was written for a bad config"; fail=1; }
expect 2 "policies.radius" -- "$mpslab" run "$src/experiments/dam_break/dam_break.toml" --set policies.radius=avg
touch "$work/afile"
expect 2 "cannot create the run folder" -- "$mpslab" run "$src/experiments/dam_break/dam_break.toml" \
  --set time.end=0.001 --out "$work/afile/run"
expect 2 "PETSc options must start with -ppe_" -- "$mpslab" run "$src/experiments/dam_break/dam_break.toml" -ksp_type cg
expect 0 "run complete" -- "$mpslab" run "$src/experiments/dam_break/dam_break.toml" --set particles.l0=0.01 --set time.dt_max=1e-3 \
  --set time.end=0.005 --out "$work/ok"
grep -q '"status": "completed"' "$work/ok/summary.json" || { echo "FAILED: summary.json not completed"; fail=1; }

# mpslab operators on a hand-made cloud: a 7 x 7 lattice, u = (x, 0), p = y: the centre particle has n = n0,
# div u = 1 and grad p = (0, 1) with the classic operators.
{
  echo "x,y,diameter,kind,u,v,p"
  for j in 0 1 2 3 4 5 6; do for i in 0 1 2 3 4 5 6; do
    echo "0.0$i,0.0$j,0.01,fluid,0.0$i,0,0.0$j"
  done; done
} >"$work/cloud.csv"
expect 0 "" -- "$mpslab" operators "$work/cloud.csv" --out "$work/values.csv"
head -1 "$work/values.csv" | grep -q "n,n_x,n_y,div_u,grad_p_x,grad_p_y,lap_p" || { echo "FAILED: operators columns"; fail=1; }
/usr/bin/python3 - "$work/values.csv" <<'PY' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
c = rows[24]  # the centre of the 7 x 7 lattice
ok = abs(float(c["n"]) - 6.5397) < 1e-3 and abs(float(c["div_u"]) - 1) < 1e-9 and abs(float(c["grad_p_y"]) - 1) < 1e-9
print("ok: operators on a lattice" if ok else f"FAILED: operators on a lattice: {c}")
sys.exit(0 if ok else 1)
PY
printf 'x,y,diameter,kind,u,v,p\n0,0,0.01,gas,0,0,0\n' >"$work/badcloud.csv"
expect 2 "badcloud.csv" -- "$mpslab" operators "$work/badcloud.csv" --out "$work/bad.csv"
# Devices, missing files and failed writes: a device is refused before it is read (it never ends), a write that
# fails is a fault (exit 3), also on standard output.
expect 2 "/dev/zero: expected a cloud file, got a device" -- "$mpslab" operators /dev/zero
expect 2 "no_such.csv: expected a cloud file, got no such file" -- "$mpslab" operators "$work/no_such.csv"
expect 3 "/dev/full: write failed" -- "$mpslab" operators "$work/cloud.csv" --out /dev/full
expect 3 "cannot write to standard output" -- bash -c "'$mpslab' list >/dev/full"
expect 3 "cannot write to standard output" -- bash -c "'$mpslab' operators '$work/cloud.csv' >/dev/full"
# A --set value is one TOML value: more (after a line break) is refused, not dropped.
expect 2 "expected one value after '='" -- "$mpslab" run "$src/tests/bad_inputs/valid.toml" --out "$work/two" \
  --set "$(printf 'time.end=0.01\n[geometry]\ntank_width=-1')"
[ -e "$work/two" ] && { echo "FAILED: a run folder was written for a two-value --set"; fail=1; }
# gravity is a top-level key: --set gravity=value sets it.
expect 0 "run complete" -- "$mpslab" run "$src/tests/bad_inputs/valid.toml" --out "$work/g" --set gravity=5 \
  --set time.end=0.002 --set output.progress=false
grep -q '^gravity = 5' "$work/g/resolved.toml" || { echo "FAILED: --set gravity=5 not in resolved.toml"; fail=1; }
exit $fail
