#!/usr/bin/env bash
# mpslab sweep end to end: a tiny sweep of 4 runs (a few steps each) runs; a killed sweep resumes without
# redoing finished runs; shards 1/2 and 2/2 together cover the product exactly; bad sweep files fail before
# anything runs (duplicates, malformed or unmatched excludes, too many combinations, malformed shards, a --set of a
# swept key, values that resolve to one config, runs a run would refuse: a bad particle file, too much memory);
# another --set reruns finished runs; long folder names are cut with a hash; two sweeps at once never run one run twice;
# a combination that cannot run (CG on an EMPS matrix) is reported and the others go on; SIGTERM reaches the runs.
set -u
mpslab=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$1"; then echo "ok: $2"; else echo "FAILED: $2"; fail=1; fi; }

cat >"$work/tiny.sweep.toml" <<TOML
base = "$src/experiments/dam_break/dam_break.toml"
[sweep]
"policies.constraint" = ["density", "divergence"]
"particles.l0" = [0.02, 0.01]
TOML
steps=(--set time.max_steps=3 --set "output.snapshot_times=[0.0]")
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/full" --jobs 2 "${steps[@]}" >"$work/full.log" 2>&1
check '[ $? -eq 0 ]' "tiny sweep exits 0"
check '[ $(ls "$work"/full/*/summary.json | wc -l) -eq 4 ]' "4 run folders with a summary"
check '[ $(wc -l <"$work/full/results.csv") -eq 5 ]' "results.csv has a header and 4 rows"
check 'grep -q "policies.constraint" "$work/full/results.md"' "results.md names the swept keys"
check 'head -1 "$work/full/results.csv" | grep -q "validation.volume_drift"' "results.csv carries summary metrics"

# Resume: a run killed before its summary was written is redone, the finished ones are not touched.
victim=$(ls -d "$work"/full/*/ | head -1)
rm "$victim/summary.json"
before=$(stat -c %Y "$work"/full/*/summary.json | sort | tr '\n' ' ')
sleep 1
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/full" "${steps[@]}" >"$work/resume.log" 2>&1
check 'grep -q "1 ran (0 failed), 3 already finished" "$work/resume.log"' "resume runs only the missing run"
after=$(stat -c %Y "$work"/full/*/summary.json | sort | tr '\n' ' ')
check '[ -f "$victim/summary.json" ]' "the killed run is finished"

# Shards: 1/2 and 2/2 together give exactly the four runs, without overlap.
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/shards" --shard 1/2 "${steps[@]}" >/dev/null 2>&1
n1=$(ls "$work"/shards/*/summary.json | wc -l)
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/shards" --shard 2/2 "${steps[@]}" >"$work/shard2.log" 2>&1
check '[ "$n1" -eq 2 ]' "shard 1/2 runs half of the product"
check 'grep -q "2 ran (0 failed), 0 already finished" "$work/shard2.log"' "shard 2/2 runs the other half"
check '[ "$(ls "$work/shards" | grep -v results | sort)" = "$(ls "$work/full" | grep -v results | sort)" ]' \
  "the shards cover the same runs as the whole sweep"

# Bad sweep files fail with exit 2 before anything runs.
bad() { # name body pattern
  printf 'base = "%s/experiments/dam_break/dam_break.toml"\n%s\n' "$src" "$2" >"$work/$1.sweep.toml"
  name=$1 pattern=$3
  out=$("$mpslab" sweep "$work/$name.sweep.toml" --out "$work/bad_$name" 2>&1); rc=$?
  check '[ $rc -eq 2 ] && grep -q -- "$pattern" <<<"$out" && [ ! -e "$work/bad_$name" ]' \
    "bad sweep ($name) -> exit 2, '$pattern'"
}
bad unknown_key '[sweep]
"policies.radiuss" = ["uniform"]' "policies.radiuss"
bad empty_list '[sweep]
"particles.l0" = []' "non-empty list"
bad wrong_type '[sweep]
"particles.l0" = ["fine"]' "expected a number"
check '"$mpslab" sweep "$work/nosuch.sweep.toml" >/dev/null 2>&1; [ $? -eq 2 ]' "missing sweep file -> exit 2"
bad exclude_table '[sweep]
"policies.constraint" = ["density", "divergence"]
[exclude]
"policies.constraint" = "density"' "got a single \[exclude\] table"
bad exclude_unmatched '[sweep]
"policies.constraint" = ["density", "divergence"]
[[exclude]]
"policies.constraint" = "mixed"' "matches no combination"
bad exclude_empty '[sweep]
"policies.constraint" = ["density", "divergence"]
[[exclude]]' "an empty \[\[exclude\]\] table"
bad duplicate_number '[sweep]
"particles.l0" = [0.02, 2e-2]' "the value 0.02 is given twice"
bad duplicate_integer_float '[sweep]
"time.max_steps" = [3, 4, 3]' "the value 3 is given twice"
bad duplicate_string '[sweep]
"policies.constraint" = ["density", "divergence", "density"]' "the value density is given twice"
bad too_many '[sweep]
"time.courant" = [0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19]
"time.dt_max" = [1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 6e-4, 7e-4, 8e-4, 9e-4, 1e-3]
"fluid.viscosity" = [1e-6, 2e-6, 3e-6, 4e-6, 5e-6, 6e-6, 7e-6, 8e-6, 9e-6, 1e-5]
"policies.beta" = [0.9, 0.91, 0.92, 0.93, 0.94, 0.95, 0.96, 0.97, 0.98, 0.99]
"policies.re_n" = [2.0, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9]
"policies.re_lap" = [3.0, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 3.7, 3.8, 3.9]
"policies.area_c" = [0.9, 0.91, 0.92, 0.93, 0.94, 0.95, 0.96, 0.97, 0.98, 0.99]' "has 10000000 combinations, more than the limit of 10000"
# A --set of a swept key, or values that resolve to one config, would run one run twice under two names.
out=$("$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/bad_set_swept" --set policies.constraint=density 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "sweeps .policies.constraint.: expected the key in \[sweep\] or in --set, not both" <<<"$out" && [ ! -e "$work/bad_set_swept" ]' \
  "--set of a swept key -> exit 2"
printf 'kind,diameter,density,x,y,u,v,group\nfluid,0.01,1000,0.1,0.1,0,0,-1\nfluid,0.01,1000,0.11,0.1,0,0,-1\n' \
  >"$work/two.csv"
printf '[geometry]\ntank_width = 0.6\ntank_height = 0.4\n[particles]\nl0 = 0.01\nfile = "two.csv"\n[time]\nend = 0.01\n' \
  >"$work/two.toml"
printf 'base = "two.toml"\n[sweep]\n"particles.file" = ["two.csv", "./two.csv"]\n' >"$work/same.sweep.toml"
out=$("$mpslab" sweep "$work/same.sweep.toml" --out "$work/bad_same" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "resolve to the same config" <<<"$out" && [ ! -e "$work/bad_same" ]' \
  "two sweep values that resolve to one config (two.csv, ./two.csv) -> exit 2"
# Runs whose particles, soil or memory a run would refuse are refused when the sweep is read: nothing runs.
printf 'base = "%s"\n[sweep]\n"policies.re_n" = [2.1, 3.1]\n' "$src/tests/bad_inputs/cloud_fluid_in_wall.toml" \
  >"$work/badcloud.sweep.toml"
out=$("$mpslab" sweep "$work/badcloud.sweep.toml" --out "$work/bad_cloud" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "run .re_n=2.1.: .*cloud_fluid_in_wall.csv:3: a fluid particle .* inside a wall" <<<"$out" && [ ! -e "$work/bad_cloud" ]' \
  "a sweep over a bad particle file -> exit 2 before anything runs"
printf 'base = "%s"\n[sweep]\n"particles.l0" = [0.02, 7e-5]\n' "$src/tests/bad_inputs/valid.toml" >"$work/memory.sweep.toml"
out=$("$mpslab" sweep "$work/memory.sweep.toml" --out "$work/bad_memory" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -qE "run .l0=7e-05.: .*(the run needs about .* GB|expected at most 5e7 lattice cells)" <<<"$out" && [ ! -e "$work/bad_memory" ]' \
  "a sweep with a run too large for the memory -> exit 2 before anything runs"
# A sweep into a folder that holds a run is refused.
mkdir -p "$work/a_run" && echo "t" >"$work/a_run/timeseries.csv"
out=$("$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/a_run" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "the folder holds a run (timeseries.csv)" <<<"$out" && [ "$(ls "$work/a_run")" = "timeseries.csv" ]' \
  "a sweep into a run folder -> exit 2"
for shard in 1.5/2 1/2/3 1/2x 0/2 3/2 /2 1/; do
  out=$("$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/bad_shard" --shard "$shard" 2>&1); rc=$?
  check '[ $rc -eq 2 ] && grep -q -- "--shard $shard: expected" <<<"$out" && [ ! -e "$work/bad_shard" ]' \
    "--shard $shard -> exit 2"
done

# Another --set reruns the finished runs (their resolved config differs); the same one reuses them.
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/full" --set time.max_steps=2 --set "output.snapshot_times=[0.0]" \
  >"$work/other_set.log" 2>&1
check 'grep -q "4 ran (0 failed), 0 already finished" "$work/other_set.log"' "another --set reruns every run"
check '[ "$(grep -h "\"steps\"" "$work"/full/*/summary.json | sort -u | tr -d " ,")" = "\"steps\":2" ]' \
  "the rerun runs have the new setting"

# Every policy axis at once: the folder names are cut to the filesystem's limit with a hash, deterministically.
{
  printf 'base = "%s/experiments/dam_break/dam_break.toml"\n[sweep]\n' "$src"
  for a in radius=uniform weight=none gradient=classic divergence=classic laplacian=classic \
    free_surface=number_density constraint=density collision=on ppe_density=pair_average negative_pressure=clamp \
    surface_pressure=particle soil_pressure=pore_pressure soil_boundary=dirichlet shifting=off escape=remove; do
    printf '"policies.%s" = ["%s"]\n' "${a%%=*}" "${a#*=}"
  done
  printf '"particles.l0" = [0.02, 0.025]\n'
} >"$work/long.sweep.toml"
"$mpslab" sweep "$work/long.sweep.toml" --out "$work/long" "${steps[@]}" >"$work/long.log" 2>&1
check '[ $? -eq 0 ] && [ $(ls "$work"/long/*/summary.json | wc -l) -eq 2 ]' "a sweep over every policy axis runs"
check '[ $(ls "$work/long" | awk "{ print length }" | sort -n | tail -1) -le 200 ] && ls "$work/long" | grep -q "~[0-9a-f]\{16\}$"' \
  "long folder names are cut to 200 bytes with a hash suffix"
check 'grep -q "policies.escape=.remove." "$work"/long/*/sweep_parameters.txt' "the full parameters are in the folder"
"$mpslab" sweep "$work/long.sweep.toml" --out "$work/long" "${steps[@]}" >"$work/long2.log" 2>&1
check 'grep -q "0 ran (0 failed), 2 already finished" "$work/long2.log"' "the cut names are the same on a rerun"

# Two sweeps over one folder at once never run one combination twice, and together finish all.
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/race" "${steps[@]}" >"$work/race1.log" 2>&1 &
first=$!
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/race" "${steps[@]}" >"$work/race2.log" 2>&1
wait $first
ran=$(( $(grep -c "^  \[done\]" "$work/race1.log") + $(grep -c "^  \[done\]" "$work/race2.log") ))
check '[ "$ran" -le 4 ] && [ $(grep -l "\"status\": \"completed\"" "$work"/race/*/summary.json | wc -l) -eq 4 ]' \
  "two sweeps at once: 4 runs completed, none run twice ($ran ran)"
"$mpslab" sweep "$work/tiny.sweep.toml" --out "$work/race" "${steps[@]}" >"$work/race3.log" 2>&1
check 'grep -q "0 ran (0 failed), 4 already finished" "$work/race3.log" && [ $(wc -l <"$work/race/results.csv") -eq 5 ]' \
  "after the race every run is finished and in results.csv"

# A combination that cannot work (CG on the general matrix of a size-weighted kernel) is refused when the sweep
# is read, naming the run; left out with [[exclude]], the others run.
cat >"$work/refuse.sweep.toml" <<TOML
base = "$src/experiments/dam_break/dam_break.toml"
[sweep]
"policies.weight" = ["none", "length_ratio"]
"solver.name" = ["eigen_cg_jacobi", "umfpack"]
TOML
"$mpslab" sweep "$work/refuse.sweep.toml" --out "$work/refuse" --set particles.l0=0.02 \
  "${steps[@]}" >"$work/refuse.log" 2>&1
check '[ $? -eq 2 ]' "a sweep with a combination the solver cannot solve exits 2"
check 'grep -q "needs a symmetric PPE matrix" "$work/refuse.log"' "the refusal says why"
check 'grep -q "length_ratio" "$work/refuse.log"' "the refusal names the run"
check '[ ! -e "$work/refuse/results.csv" ]' "nothing ran"
cat >>"$work/refuse.sweep.toml" <<TOML
[[exclude]]
"policies.weight" = "length_ratio"
"solver.name" = "eigen_cg_jacobi"
TOML
"$mpslab" sweep "$work/refuse.sweep.toml" --out "$work/refuse" --set particles.l0=0.02 \
  "${steps[@]}" >"$work/refuse.log" 2>&1
check '[ $? -eq 0 ]' "with the combination excluded the sweep runs"
check 'grep -q "3 ran (0 failed)" "$work/refuse.log"' "the three other runs ran"
# SIGTERM to a sweep reaches its runs: each running one writes a checkpoint, and the sweep exits 130.
printf 'base = "%s/experiments/dam_break/dam_break.toml"\n[sweep]\n"policies.constraint" = ["density", "divergence"]\n' \
  "$src" >"$work/stop.sweep.toml"
"$mpslab" sweep "$work/stop.sweep.toml" --out "$work/stopped" --jobs 2 --set particles.l0=0.01 --set time.end=1.0 \
  --set "output.snapshot_times=[0.0]" >"$work/stopped.log" 2>&1 &
sweep_pid=$!
for _ in $(seq 100); do [ $(ls "$work"/stopped/*/timeseries.csv 2>/dev/null | wc -l) -ge 2 ] && break; sleep 0.1; done
sleep 0.5
kill -TERM $sweep_pid
wait $sweep_pid
rc=$?
check '[ $rc -eq 130 ] && [ $(ls "$work"/stopped/*/checkpoint.bin | wc -l) -ge 2 ] && grep -q "sweep interrupted" "$work/stopped.log"' \
  "SIGTERM to a sweep: exit 130, its runs wrote checkpoints"

exit $fail
