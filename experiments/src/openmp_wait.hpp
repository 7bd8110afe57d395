// OpenMP threads that spin only briefly at a barrier before they sleep, unless the user chose.
//
// libgomp spins about 300,000 times at every barrier before it sleeps (OMP_WAIT_POLICY and
// GOMP_SPINCOUNT unset). On a machine whose cores are shared with other processes a spinning thread
// burns the time slice its partner needs: the textbook dam break on 2 threads took 518 s instead of
// 14.7 s (82 vs 2.3 us per particle-step, load average 7-8). Measured on this machine, textbook
// case, 2 threads, us per particle-step (docs/performance.md):
//   idle:                  active 1.33-1.45, GOMP_SPINCOUNT=1000 1.40-1.45, passive 1.66-1.91
//   two busy loops beside: passive 3.3, GOMP_SPINCOUNT=1000 3.6, GOMP_SPINCOUNT=10000 5.4
// so a short spin (1,000) is as fast as spinning on an idle machine and close to sleeping on a busy
// one. libgomp reads the variables when it is loaded, before main, so the process sets
// GOMP_SPINCOUNT and executes itself again once, and says so: summary.json's `openmp_wait` names
// the wait policy of the run and who chose it (openmp_wait_policy()). Setting OMP_WAIT_POLICY or
// GOMP_SPINCOUNT yourself chooses and skips the re-execution.
#pragma once

#include <string>

namespace mpslab {

// Sets GOMP_SPINCOUNT=1000 and re-executes /proc/self/exe with argv when neither OMP_WAIT_POLICY
// nor GOMP_SPINCOUNT is set; returns (doing nothing) otherwise or when the re-execution fails.
void prefer_short_openmp_spin(char** argv);

// "GOMP_SPINCOUNT=1000 (set by mpslab)", "OMP_WAIT_POLICY=passive (from the environment)", ...: the
// wait policy this process runs with.
std::string openmp_wait_policy();

} // namespace mpslab
