#!/usr/bin/env bash
# Run folders are never damaged by a refused command, and every failure leaves a record:
#   - --out on a folder holding a finished run is refused (exit 2) and leaves it byte-identical; --overwrite
#     replaces it, but only once the new config is valid;
#   - --resume refuses a corrupt, truncated, empty, foreign or random checkpoint, an edited resolved.toml, a
#     missing, cut or edited time series, a missing or replaced snapshot, and a complete run with exit 2, naming
#     the file, and leaves the folder byte-identical;
#   - one process at a time writes a run folder; a read-only folder is refused up front;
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
refused() { # name file-at-fault pattern command...   (on a copy of the run as an interruption leaves it)
  local name=$1 file=$2 pattern=$3; shift 3
  rm -rf "$work/$name"; cp -r "$work/done" "$work/$name"; rm "$work/$name/summary.json"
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
refused other_version checkpoint.bin "format 2, this build reads format 5" \
  'python3 -c "b=bytearray(open(\"checkpoint.bin\",\"rb\").read()); b[8]=2; open(\"checkpoint.bin\",\"wb\").write(b)"'
refused huge_string_length checkpoint.bin "checksum mismatch|corrupt" \
  'python3 -c "b=bytearray(open(\"checkpoint.bin\",\"rb\").read()); b[36:44]=b\"\\xff\"*8; open(\"checkpoint.bin\",\"wb\").write(b)"'
refused edited_config checkpoint.bin "another config" "sed -i 's/^end = .*/end = 0.04/' resolved.toml"
refused broken_config resolved.toml "expected a finite number" "sed -i 's/^end = .*/end = -1.0/' resolved.toml"
refused no_time_series timeseries.csv "missing" 'rm timeseries.csv'
refused cut_time_series timeseries.csv "shorter than" 'truncate -s 50 timeseries.csv'
refused no_checkpoint checkpoint.bin "missing" 'rm checkpoint.bin'

# The outputs the checkpoint covers (their FNV-1a hashes are in it), and the header's own config hash.
refused edited_series_row timeseries.csv "hashes differ" \
  'python3 -c "b=bytearray(open(\"timeseries.csv\",\"rb\").read()); i=b.index(b\"\\n\")+3; b[i]=ord(\"7\") if b[i]!=ord(\"7\") else ord(\"8\"); open(\"timeseries.csv\",\"wb\").write(b)"'
refused replaced_snapshot snapshot_0000.vtu "hashes differ" 'echo "<VTKFile/>" >snapshot_0000.vtu'
refused removed_snapshot snapshot_0000.vtu "missing, expected the snapshot" 'rm snapshot_0000.vtu'
refused header_config_hash checkpoint.bin "header is corrupt" \
  'python3 -c "b=bytearray(open(\"checkpoint.bin\",\"rb\").read()); b[30]^=1; open(\"checkpoint.bin\",\"wb\").write(b)"'
# A complete run has nothing to resume; a folder with only a run's snapshots still holds a run.
out=$("$mpslab" run --resume "$work/done" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "the run is complete" <<<"$out" && [ "$(listing "$work/done")" = "$before" ]' \
  "resume of a complete run: exit 2, folder untouched"
mkdir -p "$work/snapshots_only" && cp "$work/done/snapshot_0000.vtu" "$work/snapshots_only/"
listed=$(listing "$work/snapshots_only")
out=$("$mpslab" run "$dam" --out "$work/snapshots_only" "${quick[@]}" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "holds a run (snapshot_0000.vtu)" <<<"$out" && [ "$(listing "$work/snapshots_only")" = "$listed" ]' \
  "--out on a folder holding only a run's snapshot: exit 2, folder untouched"

# One process at a time in a run folder: a second run, a resume or an --overwrite is refused while one runs.
"$mpslab" run "$dam" --out "$work/busy" --set particles.l0=0.01 --set time.end=5 --set "output.snapshot_times=[0.0]" \
  --set output.progress=false --set output.checkpoint_steps=5 >/dev/null 2>&1 &
busy=$!
for _ in $(seq 100); do [ -f "$work/busy/checkpoint.bin" ] && break; sleep 0.1; done
out=$("$mpslab" run --resume "$work/busy" 2>&1); rc1=$?
out2=$("$mpslab" run "$dam" --out "$work/busy" --overwrite "${quick[@]}" 2>&1); rc2=$?
kill -TERM $busy; wait $busy
check '[ $rc1 -eq 2 ] && [ $rc2 -eq 2 ] && grep -q "another mpslab process is running in this folder" <<<"$out" && grep -q "another mpslab process" <<<"$out2"' \
  "a resume and an --overwrite of a folder another process runs in: exit 2"

# A read-only file system: refused up front (exit 2) for --out and --resume, nothing written (root only: mount).
if [ "$(id -u)" -eq 0 ] && mkdir -p "$work/ro" && mount -t tmpfs -o size=4m tmpfs "$work/ro" 2>/dev/null; then
  cp -r "$work/done" "$work/ro/run" && rm "$work/ro/run/summary.json" && mkdir "$work/ro/empty"
  mount -o remount,ro "$work/ro"
  out=$("$mpslab" run --resume "$work/ro/run" 2>&1); rc1=$?
  out2=$("$mpslab" run "$dam" --out "$work/ro/empty" "${quick[@]}" 2>&1); rc2=$?
  out3=$("$mpslab" run "$dam" --out "$work/ro/empty/new" "${quick[@]}" 2>&1); rc3=$?
  umount "$work/ro"
  check '[ $rc1 -eq 2 ] && [ $rc2 -eq 2 ] && [ $rc3 -eq 2 ] && grep -q "Read-only file system" <<<"$out$out2$out3"' \
    "a read-only folder: --resume, --out and a new folder below it exit 2"
else
  echo "ok: (skipped: the read-only file system needs root to mount a tmpfs)"
fi

# A full disk: every write is checked.
for limit in 8 40; do # KiB: the first snapshot fails, or the time series later on
  (ulimit -f $limit; "$mpslab" run "$dam" --out "$work/full$limit" --set particles.l0=0.01 --set time.end=0.1 \
    --set output.timeseries_interval=0.0005 --set "output.snapshot_times=[0.0, 0.1]" --set output.progress=false \
    >"$work/full$limit.log" 2>&1); rc=$?
  check '[ $rc -eq 3 ] && grep -q "\"status\": \"failed\"" "$work/full$limit/summary.json" && grep -q "File too large" "$work/full$limit/summary.json"' \
    "a full disk at $limit KiB: exit 3, \"status\": \"failed\" naming the write"
done
# A disk that fills at the summary itself: exit 3, and the message says no summary.json was written.
if [ "$(id -u)" -eq 0 ] && mkdir -p "$work/tiny" && mount -t tmpfs -o size=100k tmpfs "$work/tiny" 2>/dev/null; then
  out=$("$mpslab" run "$dam" --out "$work/tiny/run" "${quick[@]}" --set "output.snapshot_times=[0.0, 0.05]" 2>&1); rc=$?
  summary=$([ -f "$work/tiny/run/summary.json" ] && grep -o '"status": "[a-z]*"' "$work/tiny/run/summary.json")
  umount "$work/tiny"
  check '[ $rc -eq 3 ] && { grep -q "no .*summary.json could be written" <<<"$out" || [ "$summary" = "\"status\": \"failed\"" ]; }' \
    "a disk full at the summary: exit 3, never a summary that is missing but named"
fi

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
