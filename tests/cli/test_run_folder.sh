#!/usr/bin/env bash
# Run folders are never damaged by a refused command, and every failure leaves a record:
#   - --out on a folder holding a finished run is refused (exit 2) and leaves it byte-identical; --overwrite
#     replaces it, but only once the new config is valid;
#   - --resume refuses a corrupt, truncated, empty, foreign or random checkpoint, an edited resolved.toml and a
#     missing or cut time series with exit 2, naming the file, and leaves the folder byte-identical;
#   - a full disk (ulimit -f) gives exit 3 and "status": "failed", never "completed";
#   - a fault in the dry settling and a config with a non-UTF-8 name leave a summary.json.
#   test_run_folder.sh MPSLAB SOURCE_DIR
set -u
mpslab=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
fail=0
check() { if eval "$1"; then echo "ok: $2"; else echo "FAILED: $2"; fail=1; fi; }
listing() { (cd "$1" && find . -type f | sort | xargs md5sum); }
dam=$src/experiments/dam_break/dam_break.toml
quick=(--set particles.l0=0.02 --set time.end=0.05 --set "output.snapshot_times=[0.0]" --set output.progress=false)

"$mpslab" run "$dam" --out "$work/done" "${quick[@]}" --set output.checkpoint_steps=5 >/dev/null 2>&1
check '[ $? -eq 0 ] && [ -f "$work/done/checkpoint.bin" ]' "a finished run with a checkpoint"
before=$(listing "$work/done")

# --out on a finished run.
out=$("$mpslab" run "$dam" --out "$work/done" "${quick[@]}" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "the folder holds a run" <<<"$out" && [ "$(listing "$work/done")" = "$before" ]' \
  "--out on a finished run: exit 2, folder untouched"
out=$("$mpslab" run "$dam" --out "$work/done" --overwrite "${quick[@]}" --set time.end=-1 2>&1); rc=$?
check '[ $rc -eq 2 ] && [ "$(listing "$work/done")" = "$before" ]' \
  "--overwrite with a bad config: exit 2, folder untouched"
cp -r "$work/done" "$work/again"
"$mpslab" run "$dam" --out "$work/again" --overwrite "${quick[@]}" --set time.end=0.02 >/dev/null 2>&1
check '[ $? -eq 0 ] && grep -q "\"status\": \"completed\"" "$work/again/summary.json" && [ ! -f "$work/again/checkpoint.bin" ]' \
  "--overwrite with a valid config replaces the run (the old checkpoint is gone)"

# --resume refusals: exit 2, the file named, the folder byte-identical.
refused() { # name file-at-fault pattern command...
  local name=$1 file=$2 pattern=$3; shift 3
  rm -rf "$work/$name"; cp -r "$work/done" "$work/$name"
  (cd "$work/$name" && eval "$@")
  local listed; listed=$(listing "$work/$name")
  out=$("$mpslab" run --resume "$work/$name" 2>&1); rc=$?
  check '[ $rc -eq 2 ] && grep -q -- "$file" <<<"$out" && grep -qE -- "$pattern" <<<"$out" && [ "$(listing "$work/$name")" = "$listed" ]' \
    "resume refuses $name: exit 2, names $file, folder untouched"
}
refused flipped_byte checkpoint.bin "checksum mismatch" \
  'python3 -c "b=bytearray(open(\"checkpoint.bin\",\"rb\").read()); b[len(b)//2]^=4; open(\"checkpoint.bin\",\"wb\").write(b)"'
refused flipped_last_byte checkpoint.bin "checksum mismatch" \
  'python3 -c "b=bytearray(open(\"checkpoint.bin\",\"rb\").read()); b[-1]^=1; open(\"checkpoint.bin\",\"wb\").write(b)"'
refused truncated checkpoint.bin "truncated" 'truncate -s 2000 checkpoint.bin'
refused empty checkpoint.bin "empty" 'truncate -s 0 checkpoint.bin'
refused random_bytes checkpoint.bin "not an mpslab checkpoint" 'head -c 4096 /dev/urandom >checkpoint.bin'
refused other_version checkpoint.bin "format 2, this build reads format 4" \
  'python3 -c "b=bytearray(open(\"checkpoint.bin\",\"rb\").read()); b[8]=2; open(\"checkpoint.bin\",\"wb\").write(b)"'
refused huge_string_length checkpoint.bin "checksum mismatch|corrupt" \
  'python3 -c "b=bytearray(open(\"checkpoint.bin\",\"rb\").read()); b[36:44]=b\"\\xff\"*8; open(\"checkpoint.bin\",\"wb\").write(b)"'
refused edited_config checkpoint.bin "another config" "sed -i 's/^end = .*/end = 0.04/' resolved.toml"
refused broken_config resolved.toml "expected a finite number" "sed -i 's/^end = .*/end = -1.0/' resolved.toml"
refused no_time_series timeseries.csv "missing" 'rm timeseries.csv'
refused cut_time_series timeseries.csv "shorter than" 'truncate -s 50 timeseries.csv'
refused no_checkpoint checkpoint.bin "missing" 'rm checkpoint.bin'

# A full disk: every write is checked.
for limit in 8 40; do # KiB: the first snapshot fails, or the time series later on
  (ulimit -f $limit; "$mpslab" run "$dam" --out "$work/full$limit" --set particles.l0=0.01 --set time.end=0.1 \
    --set output.timeseries_interval=0.0005 --set "output.snapshot_times=[0.0, 0.1]" --set output.progress=false \
    >"$work/full$limit.log" 2>&1); rc=$?
  check '[ $rc -eq 3 ] && grep -q "\"status\": \"failed\"" "$work/full$limit/summary.json" && grep -q "File too large" "$work/full$limit/summary.json"' \
    "a full disk at $limit KiB: exit 3, \"status\": \"failed\" naming the write"
done

# Failures with a record.
cp "$src/tests/bad_inputs/valid.toml" "$work/$(printf 'name\xff\xfe').toml"
"$mpslab" run "$work/$(printf 'name\xff\xfe').toml" --out "$work/utf8" --set output.progress=false >/dev/null 2>&1
check '[ $? -eq 0 ] && python3 -c "import json; assert json.load(open(\"$work/utf8/summary.json\"))[\"status\"] == \"completed\""' \
  "a config with a non-UTF-8 name completes with a valid summary.json"
out=$("$mpslab" run "$src/experiments/seed_comparison/non_uniform.toml" --out "$work/settle" --set dem.max_overlap=1e-6 \
  --set time.end=0.01 --set output.progress=false 2>&1); rc=$?
check '[ $rc -eq 3 ] && grep -q "\"status\": \"failed\"" "$work/settle/summary.json" && grep -q "max_overlap" "$work/settle/summary.json"' \
  "a fault in the dry settling: exit 3 and a failed summary.json with the reason"

# mpslab operators on a cloud with a point at 1e308.
printf 'x,y,diameter,kind,u,v,p\n0,0,0.01,fluid,0,0,0\n1e308,0,0.01,fluid,0,0,0\n' >"$work/far.csv"
out=$("$mpslab" operators "$work/far.csv" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "far.csv:3: column .x.: expected |value| <= 1e4" <<<"$out"' "operators: x = 1e308 -> exit 2, file and line"
exit $fail
