#!/bin/bash
# mpslab beside the public MPS codes on one case and one machine: each code's whole-process wall time per
# particle-step, on 1 and 2 OpenMP threads, in interleaved runs, and the ratios (docs/performance.md).
#
#   experiments/benchmarks/peers.sh SOURCES MPSLAB [OUT]          (OUT default /tmp/mpslab_peers)
#   PEERS_ROUNDS=5 PEERS_THREADS="1 2" PEERS_RELAXATION=1.0 experiments/benchmarks/peers.sh ~/peers build/mpslab
#   PEERS_CONFIG=CONFIG.toml: another classic case (default: the textbook dam break, 6,338 particles, 1,000 steps)
#
# The peers' public sources are the caller's; this script fetches nothing and copies none of their code. Put them
# in SOURCES:
#   SOURCES/MPS-Basic   https://github.com/MPS-Basic/MPS-Basic          (needs libyaml-cpp-dev)
#   SOURCES/polymps     https://github.com/rubensamarojr/polymps       (optional; needs nlohmann-json3-dev)
#   SOURCES/libigl      https://github.com/libigl/libigl at the commit that polymps pins as its submodule (the
#                       headers only: PolyMPS includes them even when its walls are particles)
# The peers are built into OUT/build with g++ -O3 -fopenmp and the system Eigen. MPS-Basic's CMake fetches its
# dependencies at configure time and asks for OpenMP 5.0, which g++ 12 does not report, so it is compiled directly:
# its sources without its main (argparse) and its CSV loader (fast-cpp-csv-parser), which peers/mps_basic_main.cpp
# and peers/mps_basic_no_csv.cpp replace. PolyMPS is compiled from its src/ as its Makefile does.
#
# Every code runs mpslab's initial cloud (the t = 0 snapshot of mpslab's first run) with the same spacing, fixed
# time step, radii, surface threshold, compressibility, collision and gravity (peers/peer_inputs.py), and the PPE
# source relaxation PEERS_RELAXATION (mpslab's density constraint runs at 1.0). The PPE solvers are each code's own:
# mpslab the config's, MPS-Basic Eigen's BiCGSTAB, PolyMPS Eigen's CG, both at Eigen's default tolerance. The front
# at the end time (the largest fluid x within 2 l0 of the floor) is printed for each code as a check that the runs
# are the same flow. Bad input exits 2.
set -euo pipefail
[[ -n ${OMP_WAIT_POLICY:-} || -n ${GOMP_SPINCOUNT:-} ]] || export GOMP_SPINCOUNT=1000

usage() {
  echo "usage: peers.sh SOURCES MPSLAB [OUT]" >&2
  exit 2
}
[[ $# -ge 2 && $# -le 3 ]] || usage
SOURCES=$(cd "$1" 2>/dev/null && pwd) || { echo "peers.sh: source folder $1 not found" >&2; exit 2; }
MPSLAB=$2
[[ -x $MPSLAB ]] || { echo "peers.sh: $MPSLAB is not an executable mpslab binary" >&2; exit 2; }
MPSLAB=$(cd "$(dirname "$MPSLAB")" && pwd)/$(basename "$MPSLAB")
OUT=${3:-/tmp/mpslab_peers}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
CONFIG=${PEERS_CONFIG:-$ROOT/experiments/textbook_dam_break/textbook_dam_break.toml}
[[ -f $CONFIG ]] || { echo "peers.sh: config $CONFIG not found" >&2; exit 2; }
ROUNDS=${PEERS_ROUNDS:-5}
THREADS=${PEERS_THREADS:-1 2}
RELAXATION=${PEERS_RELAXATION:-1.0}
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || { echo "peers.sh: PEERS_ROUNDS=$ROUNDS, expected a positive integer" >&2; exit 2; }
[[ -f $SOURCES/MPS-Basic/src/simulation.cpp ]] ||
  { echo "peers.sh: $SOURCES/MPS-Basic/src/simulation.cpp not found; expected MPS-Basic's sources there" >&2; exit 2; }
mkdir -p "$OUT/build"
PY=/usr/bin/python3

# compile NAME LIBS FLAGS... -- SOURCES...: the sources compiled with FLAGS and linked with LIBS (one word list)
# into OUT/build/NAME/NAME, unless that binary is newer than every source
compile() {
  local name=$1 libs=$2 dir=$OUT/build/$1 flags=()
  shift 2
  while [[ $1 != -- ]]; do flags+=("$1"); shift; done
  shift
  mkdir -p "$dir"
  if [[ -x $dir/$name ]] && [[ -z $(find "$@" -newer "$dir/$name" | head -1) ]]; then
    return
  fi
  echo "# building $name from $# files"
  rm -f "$dir"/*.o "$dir/$name"
  printf '%s\n' "$@" | xargs -P "$(nproc)" -I{} sh -c \
    'g++ -O3 -DNDEBUG -fopenmp "$@" -c "{}" -o "'"$dir"'/$(echo "{}" | md5sum | cut -c1-12).o"' sh "${flags[@]}"
  # shellcheck disable=SC2086 # LIBS is a word list
  g++ -fopenmp "$dir"/*.o $libs -o "$dir/$name"
}

mapfile -t BASIC_FILES < <(find "$SOURCES/MPS-Basic/src" -name '*.cpp' ! -name main.cpp ! -path '*particles_loader/csv.cpp')
compile mps_basic -lyaml-cpp -std=c++17 -I"$SOURCES/MPS-Basic/src" -I/usr/include/eigen3 -- \
  "${BASIC_FILES[@]}" "$HERE/peers/mps_basic_main.cpp" "$HERE/peers/mps_basic_no_csv.cpp"
PEERS=(mps_basic)
if [[ -f $SOURCES/polymps/src/main.cpp ]]; then
  [[ -f $SOURCES/libigl/include/igl/AABB.h ]] ||
    { echo "peers.sh: $SOURCES/libigl/include/igl/AABB.h not found; PolyMPS needs libigl's headers" >&2; exit 2; }
  compile polymps -lstdc++fs -std=c++11 -D_GNU_SOURCE -I"$SOURCES/polymps/include" -I/usr/include/eigen3 \
    -I/usr/include/nlohmann -I"$SOURCES/libigl/include" -- "$SOURCES"/polymps/src/*.cpp
  PEERS+=(polymps)
fi

echo "# peers.sh: $(date -u +%Y-%m-%d), $(nproc) cores, mpslab $("$MPSLAB" --version 2>/dev/null | head -1)"
echo "# $ROUNDS rounds, threads $THREADS, $(basename "$CONFIG"), PPE relaxation $RELAXATION, codes: mpslab ${PEERS[*]}"
echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

# timed NAME THREADS DIR COMMAND...: one whole-process run in DIR, wall time and peak RSS in OUT/NAME.time
timed() {
  local name=$1 threads=$2 dir=$3
  shift 3
  OMP_NUM_THREADS=$threads /usr/bin/time -f "%e %M" -o "$OUT/$name.time" "$@" >"$OUT/$name.log" 2>&1 ||
    { echo "# run $name failed (see $OUT/$name.log)"; rm -f "$OUT/$name.time"; }
}

run_code() {
  local code=$1 threads=$2 round=$3 name=$1_t$2_$3
  case $code in
    mpslab)
      rm -rf "${OUT:?}/$name"
      timed "$name" "$threads" "$OUT" "$MPSLAB" run "$CONFIG" --out "$OUT/$name" --set output.progress=false ;;
    mps_basic)
      rm -rf "${OUT:?}/$name"
      "$PY" "$HERE/peers/peer_inputs.py" mps_basic "$OUT/cloud" "$OUT/$name" --threads "$threads" \
        --relaxation "$RELAXATION"
      timed "$name" "$threads" "$OUT/$name" "$OUT/build/mps_basic/mps_basic" "$OUT/$name/settings.yml" \
        "$OUT/$name/output" ;;
    polymps)
      rm -rf "${OUT:?}/$name"
      "$PY" "$HERE/peers/peer_inputs.py" polymps "$OUT/cloud" "$OUT/$name" --relaxation "$RELAXATION" \
        --template "$SOURCES/polymps/input/InputDamWall_INC.json"
      (cd "$OUT/$name" && echo case | timed "$name" "$threads" . "$OUT/build/polymps/polymps") ;;
  esac
}

# The cloud every code starts from: mpslab's t = 0 snapshot and resolved settings.
rm -rf "${OUT:?}/cloud"
"$MPSLAB" run "$CONFIG" --out "$OUT/cloud" --set output.progress=false --set time.max_steps=1 \
  --set 'output.snapshot_times=[0.0]' >"$OUT/cloud.log" 2>&1 ||
  { echo "peers.sh: mpslab could not write the initial cloud (see $OUT/cloud.log)" >&2; exit 2; }

CODES=(mpslab "${PEERS[@]}")
for round in $(seq 1 "$ROUNDS"); do
  for threads in $THREADS; do
    # The order turns each round, so that no code always runs first after a pause of the host.
    for k in $(seq 0 $((${#CODES[@]} - 1))); do
      run_code "${CODES[$(((k + round) % ${#CODES[@]}))]}" "$threads" "$round"
    done
  done
done
echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
"$PY" "$HERE/peers/peers_table.py" "$OUT" "$ROUNDS" "$THREADS" "${CODES[@]}"
