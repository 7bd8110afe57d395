#!/usr/bin/env bash
# The whole test suite: set-up (packages, build) and every test (unit, conformance, regression, MPI).
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
ctest --test-dir "${MPSLAB_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" "$@"
