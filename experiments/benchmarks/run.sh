#!/bin/bash
# Performance benchmarks, printed as one table (docs/performance.md).
#
#   experiments/benchmarks/run.sh BUILD_DIR [OUT_DIR]      (OUT_DIR default /tmp/mpslab_bench)
#   BENCH_REPEATS=3 BENCH_SCALING="1e4 1e5 1e6" BENCH_SKIP="textbook scaling sizes solver" \
#     experiments/benchmarks/run.sh build        (BENCH_SKIP: parts to leave out)
#   BENCH_SIZES_REPEATS=5 BENCH_SIZES_SOLVER=pcg_symmetrised_mic BENCH_SIZES_FORMER_SOLVER=eigen_bicgstab_ilut
#
# 1. Textbook dam break (experiments/textbook_dam_break/, 1,000 steps): timing.us_per_particle_step on 1 and 2
#    OpenMP threads (median of BENCH_REPEATS runs, interleaved), the phase split, the PPE iterations, the final
#    front, the CPU time per particle-step (user + sys: what an idle machine would show on 1 thread) and the
#    figure of the default solver eigen_cg_ic (1 thread, measured in the same run) for the ratio; then BENCH_REPEATS
#    runs with time.alternate_threads=10 (blocks of 10 steps alternately on 1 and 2 threads in one run): the
#    2-thread speed-up as the median of the block pairs' ratios, robust to the host's drifting speed.
# 2. Scaling: the same dam break at about 10^4, 10^5, 10^6 particles (l0 scaled, dt proportional to l0, a few
#    steps), PETSc GAMG and pcg_block_mic: time per step, peak RSS per particle, and the fitted exponent of time
#    per step against N.
# 3. Particle sizes: the seed's non-uniform model and the size-ratio-10 cloud against the uniform-group cloud run
#    with the same (EMPS) operators and the same solver (BENCH_SIZES_SOLVER, default pcg_symmetrised_mic), the
#    first 0.05 s after the release (the front has not reached the pile yet), BENCH_SIZES_REPEATS (default 5)
#    interleaved runs: median us per particle-step, the phase split, PPE iterations and unknowns per particle, the
#    ratio to the uniform cloud; then one run each with BENCH_SIZES_FORMER_SOLVER (default eigen_bicgstab_ilut).
# 4. Solver phases: bench_solver_phases (partition, permutation, DIC set-up, one preconditioner
#    application, the whole CG) on the textbook case's PPE system dumped at 0.15 s, 1 and 2 threads.
# 5. Instructions per particle-step (needs valgrind): callgrind counts the instructions of the step loop
#    alone (Simulation::advance: the MPS step and the soil's sub-steps, --toggle-collect) for the four clouds of part 3, the
#    same 0.05 s, 1 thread, two clouds at a time (about 4 minutes in all). A count, not a time: it does not
#    move with the host, so it resolves the few-% differences between the clouds that timed runs on a
#    shared machine cannot.
# 6. The seed case with each model's own policies (experiments/seed_comparison/): the non-uniform grains
#    (non_uniform.toml), the same at the groups' time step (dt_max = 2e-4 s), the size ratios 10 and 20, and the
#    uniform groups (uniform_group.toml), BENCH_SEED_END s of flow after the dry settling (default 1.0),
#    BENCH_SEED_REPEATS interleaved rounds (default 3) on 1 thread, then one run of the grains per round on 2
#    threads with time.alternate_threads=10: us per particle-step, the phase split, the PPE iterations, the steps,
#    and the cost per particle and simulated second, each against the groups'.
# Always quote the load average printed at the top: on a shared machine every figure is an upper bound.
set -euo pipefail
# A short OpenMP spin at barriers unless the caller chose (experiments/src/openmp_wait.hpp).
[[ -n ${OMP_WAIT_POLICY:-} || -n ${GOMP_SPINCOUNT:-} ]] || export GOMP_SPINCOUNT=1000

BUILD=${1:?usage: run.sh BUILD_DIR [OUT_DIR]}
OUT=${2:-/tmp/mpslab_bench}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
MPSLAB=$(cd "$BUILD" && pwd)/mpslab
REPEATS=${BENCH_REPEATS:-3}
SCALING=${BENCH_SCALING:-"1e4 1e5 1e6"}
SKIP=${BENCH_SKIP:-}
SIZES_REPEATS=${BENCH_SIZES_REPEATS:-5}
SIZES_SOLVER=${BENCH_SIZES_SOLVER:-pcg_symmetrised_mic}
SIZES_FORMER_SOLVER=${BENCH_SIZES_FORMER_SOLVER:-eigen_bicgstab_ilut}
SEED_END=${BENCH_SEED_END:-1.0}
SEED_REPEATS=${BENCH_SEED_REPEATS:-3}
PY=/usr/bin/python3
mkdir -p "$OUT"
cd "$ROOT"

echo "# mpslab benchmarks: $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, $(git rev-parse --short HEAD)"
echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

# fresh_folder NAME: an empty $OUT/NAME, so that a failed run leaves no earlier results that look like its own
fresh_folder() {
  rm -rf "${OUT:?}/$1"
  mkdir -p "$OUT/$1"
}

# run NAME THREADS ARGS...: one mpslab run into $OUT/NAME with peak RSS and CPU time in NAME/time.txt
run() {
  local name=$1 threads=$2
  shift 2
  fresh_folder "$name"
  OMP_NUM_THREADS=$threads /usr/bin/time -f "%M %U %S" -o "$OUT/$name.time" \
    nice "$MPSLAB" run "$@" --out "$OUT/$name" --set output.progress=false >"$OUT/$name.log" 2>&1 ||
    echo "# run $name failed (see $OUT/$name.log)"
}

TEXTBOOK=experiments/textbook_dam_break/textbook_dam_break.toml
if [[ $SKIP != *textbook* ]]; then
  for k in $(seq 1 "$REPEATS"); do
    run "textbook_t1_$k" 1 "$TEXTBOOK"
    run "textbook_t2_$k" 2 "$TEXTBOOK"
  done
  run textbook_eigen_cg_ic 1 "$TEXTBOOK" --set solver.name=eigen_cg_ic
  # The same 1,000 steps in blocks of 10, alternately on 1 and 2 threads, in one run (time.alternate_threads):
  # both thread counts meet every speed level the host goes through.
  for k in $(seq 1 "$REPEATS"); do
    run "textbook_alternating_$k" 2 "$TEXTBOOK" --set time.alternate_threads=10
  done
fi

if [[ $SKIP != *scaling* ]]; then
  for n in $SCALING; do
    # 6,338 particles at l0 = 5 mm; N ~ 1/l0^2. dt ~ l0; 10 steps (4 at 10^6).
    l0=$($PY -c "print('%.6g' % (0.005 * (6338 / $n) ** 0.5))")
    dt=$($PY -c "print('%.6g' % (2e-4 * $l0 / 0.005))")
    steps=$($PY -c "print(4 if $n >= 1e6 else 10)")
    end=$($PY -c "print('%.6g' % ($steps * $dt))")
    common=(--set "particles.l0=$l0" --set "time.dt=$dt" --set "time.end=$end"
      --set "output.snapshot_times=[]" --set "output.timeseries_interval=$end")
    run "scaling_${n}_gamg" 1 "$TEXTBOOK" "${common[@]}" --set solver.name=petsc \
      --set 'solver.petsc_options=["-ppe_ksp_type cg -ppe_pc_type gamg"]'
    run "scaling_${n}_pcg" 1 "$TEXTBOOK" "${common[@]}" --set solver.name=pcg_block_mic
  done
fi

# Parts 3 and 5: the four clouds with the same EMPS policies and the same solver (set explicitly, whatever the
# configs say). Part 3: BENCH_SIZES_REPEATS interleaved runs each, then one run each with BENCH_SIZES_FORMER_SOLVER.
# The policy set of non_uniform.toml (inverse-square Laplacian, area_covered surface, shifting,
# fluid kept off the soil's surface and out of the wall layer).
EMPS=(--set policies.radius=averaged --set policies.weight=length_ratio
  --set policies.gradient=directional --set policies.divergence=directional
  --set policies.laplacian=inverse_square --set policies.free_surface=area_covered
  --set policies.constraint=divergence --set policies.shifting=fickian
  --set policies.collision_soil_ratio=1.0 --set policies.collision_wall_ratio=0.8)
short=(--set time.end=0.05 --set "output.snapshot_times=[]")
sizes_cloud() { # sizes_cloud CLOUD SOLVER TAG [RUNNER: run (default) or count_instructions]
  local config
  case $1 in
  uniform_group) config=uniform_group ;;
  non_uniform) config=non_uniform ;;
  ratio_10) config=size_ratio_10 ;;
  water_only) config=non_uniform ;; # the same tank and water without soil: a uniform cloud of 3,258
  esac
  local extra=()
  [[ $1 == water_only ]] && extra=(--set soil.model=none)
  ${4:-run} "sizes_${1}_$3" 1 "experiments/seed_comparison/$config.toml" "${short[@]}" "${EMPS[@]}" \
    --set "solver.name=$2" "${extra[@]}"
}
if [[ $SKIP != *sizes* ]]; then
  for k in $(seq 1 "$SIZES_REPEATS"); do
    for cloud in uniform_group non_uniform ratio_10 water_only; do
      sizes_cloud "$cloud" "$SIZES_SOLVER" "$k"
    done
  done
  for cloud in uniform_group non_uniform ratio_10; do
    sizes_cloud "$cloud" "$SIZES_FORMER_SOLVER" former
  done
fi

if [[ $SKIP != *instructions* ]]; then
  if command -v valgrind >/dev/null; then
    # count_instructions NAME THREADS ARGS...: as run, under callgrind, counting the step loop only. GOMP_SPINCOUNT
    # is set so that mpslab does not execute itself again (openmp_wait.hpp) outside valgrind.
    count_instructions() {
      local name=$1 threads=$2
      shift 2
      fresh_folder "$name"
      OMP_NUM_THREADS=$threads GOMP_SPINCOUNT=1000 nice valgrind --tool=callgrind \
        --toggle-collect='mpslab::Simulation::advance*' \
        --callgrind-out-file="$OUT/$name.callgrind" "$MPSLAB" run "$@" --out "$OUT/$name" \
        --set output.progress=false >"$OUT/$name.log" 2>&1 || echo "# run $name failed (see $OUT/$name.log)"
    }
    sizes_cloud uniform_group "$SIZES_SOLVER" instructions count_instructions &
    sizes_cloud non_uniform "$SIZES_SOLVER" instructions count_instructions &
    wait
    sizes_cloud ratio_10 "$SIZES_SOLVER" instructions count_instructions &
    sizes_cloud water_only "$SIZES_SOLVER" instructions count_instructions &
    wait
  else
    echo "# valgrind not found: part 5 (instructions per particle-step) left out (apt-get install valgrind)"
  fi
fi

if [[ $SKIP != *solver* ]]; then
  # The phases of pcg_block_mic on the textbook case's PPE system at 0.15 s, 1 and 2 threads.
  run solver_dump 1 "$TEXTBOOK" --set solver.dump_time=0.15 --set time.end=0.1502
  for t in 1 2; do
    OMP_NUM_THREADS=$t MPSLAB_PPE_A="$OUT/solver_dump/ppe_A.mtx" MPSLAB_PPE_B="$OUT/solver_dump/ppe_b.mtx" \
      MPSLAB_PPE_ORDER="$OUT/solver_dump/ppe_order.mtx" \
      nice "$(dirname "$MPSLAB")/benchmarks/bench_solver_phases" --benchmark_repetitions=5 \
      --benchmark_report_aggregates_only=true >"$OUT/solver_phases_t$t.txt" 2>&1 ||
      echo "# bench_solver_phases failed (see $OUT/solver_phases_t$t.txt)"
  done
fi

if [[ $SKIP != *seed* ]]; then
  SEED=experiments/seed_comparison
  seed_short=(--set "time.end=$SEED_END" --set "output.snapshot_times=[]")
  for k in $(seq 1 "$SEED_REPEATS"); do
    run "seed_grains_$k" 1 "$SEED/non_uniform.toml" "${seed_short[@]}"
    run "seed_grains_same_dt_$k" 1 "$SEED/non_uniform.toml" "${seed_short[@]}" --set time.dt_max=2e-4
    run "seed_ratio_10_$k" 1 "$SEED/size_ratio_10.toml" "${seed_short[@]}"
    run "seed_ratio_20_$k" 1 "$SEED/size_ratio_20.toml" "${seed_short[@]}"
    run "seed_groups_$k" 1 "$SEED/uniform_group.toml" "${seed_short[@]}"
    run "seed_grains_alternating_$k" 2 "$SEED/non_uniform.toml" "${seed_short[@]}" --set time.alternate_threads=10
  done
fi

echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
BENCH_SIZES_REPEATS=$SIZES_REPEATS $PY "$ROOT/experiments/benchmarks/table.py" "$OUT" "$REPEATS" "$SCALING"
[[ $SKIP == *seed* ]] || $PY "$ROOT/experiments/benchmarks/seed_table.py" "$OUT" "$SEED_REPEATS"
if [[ $SKIP != *solver* ]]; then
  echo
  echo "## pcg_block_mic phases on the textbook PPE system at 0.15 s (bench_solver_phases, medians of 5)"
  for t in 1 2; do
    echo "threads $t:"
    grep median "$OUT/solver_phases_t$t.txt" | awk '{print "  " $1, $2, $3}' | sed 's|/real_time_median||'
  done
fi
