#!/bin/sh
# The PPE solvers side by side on the seed case's own systems: the non-uniform (EMPS grains) and the
# uniform-group (classic groups) models of experiments/seed_comparison/ each dump the PPE system of the
# first step at or after t = 0.3, 1.0 and 2.0 s after the release (solver.dump_time), and every solver
# configuration below solves each system from a zero guess to ||b - Ax|| / ||b|| <= 1e-8, five times.
#   sh experiments/solver_comparison/seed_systems.sh [BUILD_DIR]      (default: build)
# Writes runs/solver_comparison_seed-<UTC time>/ (the run folders with ppe_A.mtx, ppe_b.mtx; cases.csv;
# run.txt) and, from it, reports/solver_comparison/seed_systems.md. About 10 minutes on 2 cores.
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
cmake -S "$root" -B "$build" > /dev/null
cmake --build "$build" --target mpslab solver_comparison -j2
driver="$build/solver_comparison"
run="$root/runs/solver_comparison_seed-$(date -u +%Y%m%dT%H%M%SZ)"
mkdir -p "$run"
cases="$run/cases.csv"
export OMP_NUM_THREADS=1
{
  echo "seed-system solver comparison, $(date -u +%Y-%m-%dT%H:%M:%SZ), build $(git -C "$root" describe --always --dirty)"
  echo "command: sh experiments/solver_comparison/seed_systems.sh $*"
  echo "host: $(nproc --all) cores, $(uname -sr); one thread; tolerance 1e-8; zero initial guess; 5 repeats"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$run/run.txt"
start=$(date +%s)

# label | registered solver | PETSc options | symmetric-only
configs="pcg_block_mic|pcg_block_mic||1
pcg_symmetrised_mic|pcg_symmetrised_mic||0
eigen_cg_ic|eigen_cg_ic||1
eigen_bicgstab_ilut|eigen_bicgstab_ilut||0
cholmod|cholmod||1
umfpack|umfpack||0
petsc_cg_gamg|petsc|-ppe_ksp_type cg -ppe_pc_type gamg|1
petsc_cg_hypre|petsc|-ppe_ksp_type cg -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg|1
petsc_gmres_gamg|petsc|-ppe_ksp_type gmres -ppe_pc_type gamg|0
petsc_gmres_hypre|petsc|-ppe_ksp_type gmres -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg|0
petsc_bcgs_hypre|petsc|-ppe_ksp_type bcgs -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg|0
petsc_bcgs_ilu|petsc|-ppe_ksp_type bcgs -ppe_pc_type ilu|0"

for model in non_uniform uniform_group; do
  for t in 0.3 1.0 2.0; do
    folder="$run/${model}_t$t"
    "$build/mpslab" run "$root/experiments/seed_comparison/$model.toml" --out "$folder" \
      --set solver.dump_time="$t" --set time.end="$(awk "BEGIN { print $t + 0.002 }")" \
      --set 'output.snapshot_times=[]' > "$folder.log" 2>&1
    echo "$model t = $t s: $(grep -c . "$folder/ppe_b.mtx") lines in ppe_b.mtx" >> "$run/run.txt"
    echo "$configs" | while IFS='|' read -r label solver options symmetric_only; do
      # The EMPS matrix is general (row-scaled symmetric): the symmetric-only solvers refuse it,
      # which the driver records as a row of its own, once.
      repeats="1 2 3 4 5"
      [ "$model" = non_uniform ] && [ "$symmetric_only" = 1 ] && repeats="1"
      for k in $repeats; do
        set -- "$driver" case --config "$label" --solver "$solver" --kind "${model}_t$t" \
          --matrix "$folder/ppe_A.mtx" --rhs "$folder/ppe_b.mtx" --tolerance 1e-8 --cap 60 --out "$cases"
        [ -n "$options" ] && set -- "$@" --petsc "$options"
        "$@" < /dev/null > /dev/null 2>> "$run/run.txt" || echo "$label $model t=$t: driver exit $?" >> "$run/run.txt"
      done
    done
  done
done
{
  echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "wall time: $(( $(date +%s) - start )) s"
} >> "$run/run.txt"
/usr/bin/python3 "$root/reports/solver_comparison/seed_systems_report.py" "$run" \
  "$root/reports/solver_comparison/seed_systems.md"
echo "run folder: $run; report: $root/reports/solver_comparison/seed_systems.md"
