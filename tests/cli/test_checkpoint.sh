#!/usr/bin/env bash
# Checkpoint and resume: a run resumed from a checkpoint gives a bit-identical timeseries.csv, soil.csv and final
# snapshot to an uninterrupted run with the same thread count, for water alone and with DEM soil; SIGTERM writes a
# checkpoint and ends with exit code 130; a folder without a checkpoint cannot be resumed (exit 2).
set -u
mpslab=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=2
fail=0
check() { if eval "$1"; then echo "ok: $2"; else echo "FAILED: $2"; fail=1; fi; }

resume_matches() { # name config overrides...
  local name=$1 config=$2; shift 2
  "$mpslab" run "$config" --out "$work/$name" --set output.checkpoint_steps=15 "$@" >/dev/null 2>&1
  check '[ $? -eq 0 ] && [ -f "$work/$name/checkpoint.bin" ]' "$name: run with checkpoints completes"
  cp -r "$work/$name" "$work/$name.resumed"
  rm "$work/$name.resumed/summary.json" # as an interruption after the last checkpoint leaves it
  "$mpslab" run --resume "$work/$name.resumed" >/dev/null 2>&1
  check '[ $? -eq 0 ]' "$name: resume from the last checkpoint completes"
  for f in timeseries.csv snapshot_0001.vtu soil.csv; do
    [ -f "$work/$name/$f" ] || continue
    check 'cmp -s "$work/$name/$f" "$work/$name.resumed/$f"' "$name: resumed $f is bit-identical"
  done
}
resume_matches water "$src/experiments/dam_break/dam_break.toml" --set particles.l0=0.01 --set time.dt_max=1e-3 --set time.end=0.1 \
  --set "output.snapshot_times=[0.0, 0.1]"
resume_matches soil "$src/experiments/seed_comparison/non_uniform.toml" --set time.end=0.03 \
  --set soil.settle_time=0.01 --set "output.snapshot_times=[0.0, 0.03]" --set output.timeseries_interval=0.005
# soil.csv as the checkpoint saw it: an edited row before its point is refused (exit 2, the file named).
cp -r "$work/soil" "$work/soil.edited" && rm "$work/soil.edited/summary.json"
python3 -c "import sys; p=sys.argv[1]; b=bytearray(open(p,'rb').read()); i=b.index(b'\n')+1; b[i]=ord('7') if b[i]!=ord('7') else ord('8'); open(p,'wb').write(b)" \
  "$work/soil.edited/soil.csv"
out=$("$mpslab" run --resume "$work/soil.edited" 2>&1); rc=$?
check '[ $rc -eq 2 ] && grep -q "soil.csv: its first .* bytes differ" <<<"$out"' "soil: an edited soil.csv is refused on resume"

# SIGTERM: a checkpoint, exit code 130, no summary; resuming finishes the run identically. The run (2 s of
# flow, about 3 s on 2 idle cores) is signalled 0.5 s after its first snapshot, i.e. while it steps (the time
# series is buffered until the end, so it cannot tell progress).
"$mpslab" run "$src/experiments/dam_break/dam_break.toml" --out "$work/signal" --set particles.l0=0.01 --set time.dt_max=1e-3 \
  --set time.end=2.0 --set "output.snapshot_times=[0.0, 2.0]" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -s "$work/signal/snapshot_0000.vtu" ] && break; sleep 0.1; done
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
check '[ $rc -eq 130 ] && [ -f "$work/signal/checkpoint.bin" ] && [ ! -f "$work/signal/summary.json" ]' \
  "SIGTERM writes a checkpoint, exits 130 and leaves no summary"
"$mpslab" run --resume "$work/signal" >/dev/null 2>&1
"$mpslab" run "$src/experiments/dam_break/dam_break.toml" --out "$work/straight" --set particles.l0=0.01 --set time.dt_max=1e-3 \
  --set time.end=2.0 --set "output.snapshot_times=[0.0, 2.0]" >/dev/null 2>&1
check 'cmp -s "$work/signal/timeseries.csv" "$work/straight/timeseries.csv"' "interrupted + resumed = uninterrupted"
check 'cmp -s "$work/signal/snapshot_0001.vtu" "$work/straight/snapshot_0001.vtu"' "final state identical"

mkdir -p "$work/empty"
"$mpslab" run --resume "$work/empty" >/dev/null 2>&1
check '[ $? -eq 2 ]' "resume without a checkpoint -> exit 2"
exit $fail
