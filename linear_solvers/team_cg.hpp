// The iteration of mpslab's preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad 2003,
// alg. 9.1) in one OpenMP parallel region per call, for pcg_block_mic (pcg_block_mic.cpp):
//
//   z = M^{-1} r,  p = z,  q = A z;  repeat  alpha = (r.z) / (p.q),  x += alpha p,  r -= alpha q,
//   stop if ||r||_s <= target,  z = M^{-1} r,  beta = (r.z)_new / (r.z),  p = z + beta p,
//   q = A z + beta q
//
// with M the block DIC of block_incomplete_cholesky.hpp and ||r||_s = sqrt(sum_i (s_i r_i)^2) (s_i
// = 1, or 1 / e_i for a row-scaled system). q = A z + beta q is A p (A is linear) computed from z,
// which is complete when p is being updated, so p, q and p.q take one pass and no barrier between
// them (the recurrence drifts from A p by round-off only; the caller's true-residual check stands
// behind it). Thread t of the team owns the rows of its blocks' interiors (blocks_of), thread 0
// the separator's too, for every vector update and row of A z: the row-range partition gives each
// thread an equal load that way, part 0 less the separator (row_range_partition.hpp). Each thread
// sweeps its blocks right after its update of r (its own rows), with the separator overlapped
// (BlockIncompleteCholesky::sweep_in_team: flags, no barrier), and the convergence test waits for
// the barrier after the sweeps, which r.z needs anyway (a converged iteration's z is not used; a
// team of one tests first). Two barriers an iteration (three with a deflation,
// cluster_deflation.hpp), no atomics in the loops. A and every vector are expected in the
// partition's sweep order (interiors as contiguous row ranges, permute_symmetrically), so each
// thread streams its own block of memory. Dot products are summed per thread in row order and the
// partial sums added in thread order (every thread adds them itself, so all take the same branch):
// the result depends on the thread count only, and on one thread the arithmetic is that of a
// serial loop. ordered_sum is the same fixed-order sum for the solver's one-off sums (||b||, the
// true residual).
#pragma once

#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/cluster_deflation.hpp"
#include "linear_solvers/linear_solver.hpp"

#include <omp.h>

#include <vector>

namespace mpslab {

struct CgVectors {
  double* x; // the iterate (in and out)
  double* r; // b - A x on entry, the recursive residual on return
  double* z;
  double* p;
  double* q;
};

// Runs at most `budget` iterations from x (r = b - A x given); inverse_scale may be null (s = 1).
// With a deflation (not null), r must be deflated on entry (ClusterDeflation::start) and every z
// is projected (z -= Z E^{-1} W^T z, on thread 0, one more barrier) before it enters p.
// Returns the number of iterations done (a breakdown p.q <= 0 ends the run too).
int team_cg(const SparseMatrix& A, const BlockIncompleteCholesky& M, const double* inverse_scale,
            const CgVectors& v, double target, int budget,
            const ClusterDeflation* deflation = nullptr);

// sum over i of f(i), each thread summing one contiguous range, the ranges added in order.
template <class F>
double ordered_sum(int n, int threads, std::vector<double>& partial, F&& f) {
  partial.assign(static_cast<std::size_t>(threads), 0.0);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), count = omp_get_num_threads();
    const int lo = static_cast<int>(static_cast<long>(n) * t / count);
    const int hi = static_cast<int>(static_cast<long>(n) * (t + 1) / count);
    double s = 0.0;
    for (int i = lo; i < hi; ++i)
      s += f(i);
    partial[t] = s;
  }
  double sum = 0.0;
  for (double s : partial)
    sum += s;
  return sum;
}

} // namespace mpslab
