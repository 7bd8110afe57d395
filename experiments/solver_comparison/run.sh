#!/bin/sh
# The solver-comparison study, end to end: build the driver, run every solver configuration on the water-column
# PPE systems of N = 10^3 .. 10^6 into a run folder, fit slopes (GSL), make the report.
#   sh experiments/solver_comparison/run.sh [BUILD_DIR] [CAP_SECONDS]   (defaults: build, 40)
# About 15 minutes on this (shared) 2-core machine (README.md).
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
cap=${2:-40}
cmake -S "$root" -B "$build" > /dev/null
cmake --build "$build" --target solver_comparison -j2
driver="$build/solver_comparison"
run="$root/runs/solver_comparison-$(date -u +%Y%m%dT%H%M%SZ)"
mkdir -p "$run"
cases="$run/cases.csv"
cache="$run/systems" # binary copies of the generated systems, deleted at the end
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun=$(command -v mpirun || command -v mpiexec)
{
  echo "solver_comparison run, $(date -u +%Y-%m-%dT%H:%M:%SZ), git $(git -C "$root" rev-parse --short=12 HEAD)"
  echo "host: $(nproc) cores, $(uname -sr); per-case cap $cap s (set-up + solve); tolerance 1e-8"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$run/run.txt"
start=$(date +%s)

# label | registered solver | PETSc options | symmetric-only | ranks
configs="eigen_cg_jacobi|eigen_cg_jacobi||1|1
eigen_cg_ic|eigen_cg_ic||1|1
eigen_bicgstab_jacobi|eigen_bicgstab_jacobi||0|1
eigen_bicgstab_ilut|eigen_bicgstab_ilut||0|1
cholmod|cholmod||1|1
umfpack|umfpack||0|1
petsc_cg_icc|petsc|-ppe_ksp_type cg -ppe_pc_type icc|1|1
petsc_cg_gamg|petsc|-ppe_ksp_type cg -ppe_pc_type gamg|1|1
petsc_cg_hypre|petsc|-ppe_ksp_type cg -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg|1|1
petsc_bcgs_ilu|petsc|-ppe_ksp_type bcgs -ppe_pc_type bjacobi -ppe_sub_pc_type ilu|0|1
petsc_gmres_gamg|petsc|-ppe_ksp_type gmres -ppe_pc_type gamg|0|1
petsc_bcgs_hypre|petsc|-ppe_ksp_type bcgs -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg|0|1
petsc_cg_gamg|petsc|-ppe_ksp_type cg -ppe_pc_type gamg|1|2
petsc_cg_hypre|petsc|-ppe_ksp_type cg -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg|1|2
petsc_bcgs_ilu|petsc|-ppe_ksp_type bcgs -ppe_pc_type bjacobi -ppe_sub_pc_type ilu|0|2
petsc_bcgs_hypre|petsc|-ppe_ksp_type bcgs -ppe_pc_type hypre -ppe_pc_hypre_type boomeramg|0|2"

row() { # status kind label solver ranks N reason: a case that produced no row of its own
  echo "$3,$4,$2,$5,$6,,$1,nan,nan,nan,-1,nan,0,$cap,\"$7\"" >> "$cases"
}

for kind in classic emps; do
  echo "$configs" | while IFS='|' read -r label solver options symmetric_only ranks; do
    sizes="1000 10000 100000 1000000"
    # A symmetric-only solver refuses the EMPS matrix: recorded once, at the smallest N.
    [ "$kind" = emps ] && [ "$symmetric_only" = 1 ] && sizes="1000"
    previous=""
    blocked=""
    for n in $sizes; do
      if [ -n "$blocked" ]; then
        row over_cap_predicted "$kind" "$label" "$solver" "$ranks" "$n" "$blocked"
        continue
      fi
      # Time grows at least linearly in N: if t(N/10) * 10 exceeds the cap, N cannot fit in it.
      if [ -n "$previous" ] && awk "BEGIN { exit !($previous * 10 > $cap) }"; then
        blocked="not run: t(N/10) = $previous s, so t(N) >= 10 t(N/10) > cap $cap s"
        row over_cap_predicted "$kind" "$label" "$solver" "$ranks" "$n" "$blocked"
        continue
      fi
      set -- "$driver" case --config "$label" --solver "$solver" --kind "$kind" --n "$n" --cap "$cap" \
        --tolerance 1e-8 --cache "$cache" --out "$cases"
      [ -n "$options" ] && set -- "$@" --petsc "$options"
      if [ "$ranks" -gt 1 ]; then set -- "$mpirun" --oversubscribe -n "$ranks" "$@"; fi
      status=0
      timeout $((cap + 120)) "$@" < /dev/null || status=$?
      if [ "$status" -ne 0 ]; then
        if [ "$status" -ne 124 ]; then
          echo "$label $kind N=$n ranks $ranks: driver exit $status" >> "$run/run.txt"
          row failed "$kind" "$label" "$solver" "$ranks" "$n" "driver exit status $status"
        fi
        blocked="not run: over the cap at N/10"
        continue
      fi
      previous=$(tail -n 1 "$cases" | cut -d, -f10)
      case "$previous" in nan|"") previous="" ;; esac
    done
  done
done
rm -rf "$cache"
"$driver" fit --in "$cases" --out "$run/fits.csv" --min-n 10000
{
  echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "wall time: $(( $(date +%s) - start )) s"
} >> "$run/run.txt"
/usr/bin/python3 "$root/reports/solver_comparison/make_report.py" "$run" "$root/reports/solver_comparison"
echo "run folder: $run; report: $root/reports/solver_comparison/table.md"
