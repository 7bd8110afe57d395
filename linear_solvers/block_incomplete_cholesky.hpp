// Block-parallel modified diagonal incomplete Cholesky, "DIC" (Eisenstat 1981; Meijerink & van der
// Vorst 1977; Gustafsson 1978 for the row-sum modification; Saad 2003, "Iterative Methods for
// Sparse Linear Systems", sec. 10.3.2):
//
//   A = L_A + D_A + L_A^T (L_A strictly lower),   M = (D + L_A) D^{-1} (D + L_A^T),
//   d_i = a_ii - sum_{k<i} (a_ik / d_k) (a_ik + omega (u_k - a_ik)),   u_k = sum_{j>k} a_kj,
//
// i.e. only the pivots are computed: omega = 0 makes diag(M) = diag(A) (DIC(0)), omega = 1 makes
// the row sums of M equal those of A (the modified variant), which keeps the Poisson-like PPE's
// smooth error modes. The set-up is one pass over the rows, O(nnz).
//
// Parallel sweeps without dropping couplings: the rows are split into `blocks` parts (one per
// OpenMP thread) plus a separator, by ranges of rows or by breadth-first level sets of the matrix
// graph (row_range_partition.hpp, level_set_partition.hpp), and "k < i" above means "earlier in
// the sweep order" (the interiors of the parts, then the separator, each in increasing row). The
// interiors are not coupled to one another, so the triangular sweeps run over them in parallel and
// only the separator (a few percent of the rows) runs on one thread; M is the DIC of the
// symmetrically permuted A, and the result depends only on the number of blocks. One block is the
// factorisation in the row order.
#pragma once

#include "linear_solvers/level_set_partition.hpp"
#include "linear_solvers/linear_solver.hpp"

#include <atomic>
#include <memory>
#include <utility>
#include <vector>

namespace mpslab {

class BlockIncompleteCholesky {
public:
  // Not copyable: the factor may point into its own copy of A (a copy would point into the
  // original's); moving keeps the vectors' buffers, so it is safe.
  BlockIncompleteCholesky() = default;
  BlockIncompleteCholesky(const BlockIncompleteCholesky&) = delete;
  BlockIncompleteCholesky& operator=(const BlockIncompleteCholesky&) = delete;
  BlockIncompleteCholesky(BlockIncompleteCholesky&&) = default;
  BlockIncompleteCholesky& operator=(BlockIncompleteCholesky&&) = default;

  // Factorises A (CSR, columns in any order, a stored diagonal in every row). Throws
  // std::runtime_error on a non-positive or missing diagonal; a pivot driven to (near) zero by the
  // modification falls back to a_ii. When A is already in the sweep order (the partition's rows
  // contiguous and every row split at its diagonal: the columns before it, the diagonal, the
  // columns after it, as the PPE assembly's sorted rows and permute_symmetrically leave them) the
  // factor reads A's own arrays, which must then outlive the solves; otherwise it keeps a copy of A
  // in the sweep order, each row sorted.
  void factorise(const SparseMatrix& A, int blocks, double omega);
  // The same on a given partition of the rows (row_range_partition.hpp, level_set_partition.hpp).
  void factorise(const SparseMatrix& A, const RowPartition& partition, double omega);

  // z = M^{-1} r, block by block in parallel (sweep_in_team on a team of its own); returns r . z
  // (summed in block order).
  double apply(const double* r, double* z) const;
  // The same, called by every thread of an enclosing OpenMP team, for team_cg: the separator
  // overlapped and no barrier inside. Each
  // thread sweeps its blocks forward and tells thread 0 (a flag per block) once the rows that the
  // separator reads are done; thread 0 then sweeps the separator and tells the others, who have
  // meanwhile swept backward the rows of theirs that read nothing of the separator. The team
  // needs one barrier after it, then rz_after_barrier() is r . z. `generation` numbers the calls
  // (1, 2, ... after reset_flags(), which is called outside the parallel region).
  void sweep_in_team(const double* r, double* z, long generation) const;
  double rz_after_barrier() const;
  void reset_flags() const;
  // The blocks of thread t of a team: [first, last), contiguous.
  std::pair<int, int> blocks_of(int t, int team) const {
    const int nb = blocks();
    return {t * nb / team, (t + 1) * nb / team};
  }

  int blocks() const { return partition_.parts(); }
  const RowPartition& partition() const { return partition_; }

private:
  // Sweeps over rows[lo .. hi) of the partition: (D + L) w = r, then (D + L^T) z = D w row by row
  // (z_i = w_i - (1 / d_i) sum_{k later} a_ik z_k: a gather, like the forward sweep), and r . z.
  void forward(int lo, int hi, const double* r, double* z) const;
  void backward(int lo, int hi, double* z) const;
  double dot(int lo, int hi, const double* r, const double* z) const;
  // The pivots 1 / d_i of rows[lo .. hi), each row's diagonal place and u_i, in one pass over the
  // rows (the lower part before the diagonal, the upper part after it); returns split_rows, a row
  // with a non-positive or missing diagonal, or (check_split: sweep order = row order) not_split
  // for a row with a column on the wrong side of its diagonal.
  static constexpr int split_rows = -1, not_split = -2;
  int pivots(int lo, int hi, double omega, bool check_split);
  // pivots over the interiors in parallel, then the separator; throws on a bad diagonal; false
  // when a row was not split.
  bool all_pivots(double omega, bool check_split);

  // Copies A into own_* in the sweep order, each row sorted by sweep position.
  void copy_in_sweep_order(const SparseMatrix& A);

  RowPartition partition_;
  std::vector<int> position_; // row -> position in the sweep order partition_.rows (copy only)
  // A in the sweep order, CSR indexed by position: row rows[at] has the entries start_[at] ..
  // start_[at + 1] (columns: rows of A), the diagonal at diagonal_at_[at], the lower part L_A
  // (columns earlier in the sweep order) before it, the upper part L_A^T after it. A's own arrays,
  // or own_*.
  const int* start_ = nullptr;
  const int* column_ = nullptr;
  const double* value_ = nullptr;
  std::vector<int> diagonal_at_;
  std::vector<int> own_start_, own_column_;
  std::vector<double> own_value_;
  std::vector<double> inverse_diagonal_; // 1 / d_i
  std::vector<double> upper_;            // u_i (set-up only; kept to reuse the memory)
  mutable std::vector<double> partial_;
  // Per block b: the separator's sweeps read z of its rows before ready_at_[b] only, and its rows
  // from early_from_[b] on read nothing of the separator's z (and are not read by it).
  void find_separator_couplings();
  std::vector<int> ready_at_, early_from_;
  struct alignas(64) Flag { // one cache line each
    std::atomic<long> generation{0};
  };
  std::unique_ptr<Flag[]> flags_; // blocks() + 1: each block's forward sweep, then the separator's
};

} // namespace mpslab
