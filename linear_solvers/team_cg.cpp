// CG in one parallel region: see team_cg.hpp.
#include "linear_solvers/team_cg.hpp"

#include <omp.h>

#include <cmath>
#include <vector>

namespace mpslab {
namespace {

struct alignas(64) Partial { // one cache line per thread
  double value = 0.0;
};

double total(const std::vector<Partial>& partial) {
  double sum = 0.0;
  for (const Partial& part : partial)
    sum += part.value;
  return sum;
}

} // namespace

int team_cg(const SparseMatrix& A, const BlockIncompleteCholesky& M, const double* inverse_scale,
            const CgVectors& v, double target, int budget, const ClusterDeflation* deflation) {
  const int blocks = M.blocks();
  const auto& start = M.partition().part_start;
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const double* value = A.valuePtr();
  // Local pointers: the vectors do not alias one another (nor the matrix).
  double* __restrict x = v.x;
  double* __restrict r = v.r;
  double* __restrict z = v.z;
  double* __restrict p = v.p;
  double* __restrict q = v.q;
  std::vector<Partial> pq_part(static_cast<std::size_t>(blocks)),
      rr_part(static_cast<std::size_t>(blocks));
  int done = budget;
  M.reset_flags();
#pragma omp parallel num_threads(blocks)
  {
    // This thread's rows: its blocks' interiors, and thread 0 the separator too.
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const auto [first, last] = M.blocks_of(t, team);
    const int lo = start[first], hi = start[last];
    const int s_lo = t == 0 ? start[blocks] : n, s_hi = n;
    // z -= Z E^{-1} W^T z (z complete after the barrier after the sweeps); r.z stays that of the
    // unprojected z (Saad et al. 2000, alg. 2.1).
    auto project = [&](int thread) {
      if (!deflation)
        return;
      if (thread == 0)
        deflation->project(z);
#pragma omp barrier
    };
    auto for_mine = [&](auto&& f) {
      for (int i = lo; i < hi; ++i)
        f(i);
      for (int i = s_lo; i < s_hi; ++i)
        f(i);
    };
    long generation = 0; // the same count on every thread: the sweeps' flags
    M.sweep_in_team(r, z, ++generation);
#pragma omp barrier
    double rz = M.rz_after_barrier();
    project(t);
    double beta = 0.0;
    for (int k = 1; k <= budget; ++k) {
      // p = z + beta p and q = A p = A z + beta q in one pass (A z reads z, complete since the
      // last barrier, rather than the p other threads are writing): no barrier between them.
      double s = 0.0;
      const bool first_iteration = k == 1;
      for_mine([&](int i) {
        double qi = 0.0;
        for (int e = outer[i]; e < outer[i + 1]; ++e)
          qi += value[e] * z[column[e]];
        const double pi = first_iteration ? z[i] : z[i] + beta * p[i];
        qi = first_iteration ? qi : qi + beta * q[i];
        p[i] = pi;
        q[i] = qi;
        s += pi * qi;
      });
      pq_part[t].value = s;
#pragma omp barrier
      const double pq = total(pq_part);
      if (!(pq > 0.0)) { // breakdown: let the caller's true-residual check decide
        if (t == 0)
          done = k;
        break;
      }
      const double alpha = rz / pq;
      s = 0.0;
      for_mine([&](int i) {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        const double oi = inverse_scale ? r[i] * inverse_scale[i] : r[i];
        s += oi * oi;
      });
      rr_part[t].value = s;
      // The next z (each thread's sweeps read r on its own rows only), then one barrier for the
      // convergence test and r.z both; a converged iteration's z is not used (a team of one
      // tests before it, with no barrier to wait for).
      if (team == 1 && (std::sqrt(s) <= target || !std::isfinite(s))) {
        done = k;
        break;
      }
      M.sweep_in_team(r, z, ++generation);
#pragma omp barrier
      const double rr = total(rr_part);
      if (std::sqrt(rr) <= target || !std::isfinite(rr)) {
        if (t == 0)
          done = k;
        break;
      }
      const double rz_new = M.rz_after_barrier();
      project(t);
      beta = rz_new / rz;
      rz = rz_new;
    }
  }
  return done;
}

} // namespace mpslab
