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
#pragma omp parallel num_threads(blocks)
  {
    // This thread's rows: its block's interior, then its slice of the separator.
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const int separator = start[blocks];
    const int lo = start[t * blocks / team], hi = start[(t + 1) * blocks / team];
    const int s_lo = separator + static_cast<int>(static_cast<long>(n - separator) * t / team);
    const int s_hi =
        separator + static_cast<int>(static_cast<long>(n - separator) * (t + 1) / team);
    // z -= Z E^{-1} W^T z (z complete after apply_in_team's last barrier); r.z stays that of the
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
    // Thread t sweeps block t forward when the team has a thread per block (its rows of r are
    // then its own); otherwise a barrier comes first.
    const bool own_blocks = team == blocks;
    double rz = M.apply_in_team(r, z);
    project(t);
    double beta = 0.0;
    for (int k = 1; k <= budget; ++k) {
      // p = z + beta p and q = A p = A z + beta q in one pass (A z reads z, complete since the
      // last barrier, rather than the p other threads are writing): no barrier between them.
      double s = 0.0;
      const bool first = k == 1;
      for_mine([&](int i) {
        double qi = 0.0;
        for (int e = outer[i]; e < outer[i + 1]; ++e)
          qi += value[e] * z[column[e]];
        const double pi = first ? z[i] : z[i] + beta * p[i];
        qi = first ? qi : qi + beta * q[i];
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
      // The forward sweeps of the next z before the convergence test: one barrier for both.
      if (!own_blocks) {
#pragma omp barrier
      }
      M.forward_in_team(r, z);
#pragma omp barrier
      const double rr = total(rr_part);
      if (std::sqrt(rr) <= target || !std::isfinite(rr)) {
        if (t == 0)
          done = k;
        break;
      }
      const double rz_new = M.finish_in_team(r, z);
      project(t);
      beta = rz_new / rz;
      rz = rz_new;
    }
  }
  return done;
}

} // namespace mpslab
