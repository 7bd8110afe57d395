#!/usr/bin/env bash
# The command line as a user meets it: exit codes 0 / 2, messages naming file, line and key, nothing written for
# bad input, --version, list.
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
expect 0 "run complete" -- "$mpslab" run "$src/experiments/dam_break/dam_break.toml" --set particles.l0=0.01 \
  --set time.end=0.005 --out "$work/ok"
grep -q '"status": "completed"' "$work/ok/summary.json" || { echo "FAILED: summary.json not completed"; fail=1; }
exit $fail
