// The OpenMP wait policy a run had, for summary.json (build.openmp_wait).
//
// libgomp spins about 300,000 times at every barrier before it sleeps (OMP_WAIT_POLICY and
// GOMP_SPINCOUNT unset). On a machine whose cores are shared with other processes a spinning thread
// burns the time slice its partner needs: the textbook dam break on 2 threads took 518 s instead of
// 14.7 s (82 vs 2.3 us per particle-step, load average 7-8). Measured on a 2-core machine, textbook
// case, 2 threads, us per particle-step (docs/performance.md):
//   idle:                  active 1.33-1.45, GOMP_SPINCOUNT=1000 1.40-1.45, passive 1.66-1.91
//   two busy loops beside: passive 3.3, GOMP_SPINCOUNT=1000 3.6, GOMP_SPINCOUNT=10000 5.4
// libgomp reads the variables when it is loaded, before main, so mpslab cannot choose for the
// process it runs in: the benchmark scripts (experiments/benchmarks/) set GOMP_SPINCOUNT=1000
// unless the caller chose, and so should a user on a shared machine.
#pragma once

#include <string>

namespace mpslab {

// "GOMP_SPINCOUNT=1000", "OMP_WAIT_POLICY=passive", or libgomp's default: the wait policy of this
// process, from its environment.
std::string openmp_wait_policy();

} // namespace mpslab
