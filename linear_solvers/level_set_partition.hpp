// Partition of the unknowns of a sparse matrix into connected, compact parts by breadth-first level
// sets of its graph (Cuthill & McKee 1969; pseudo-peripheral start node: George & Liu 1979,
// "An implementation of a pseudoperipheral node finder"; Saad 2003, sec. 3.3.1):
//
//   rows i and k are adjacent when a_ik != 0; from a pseudo-peripheral row of each connected
//   component (the last row reached by a BFS from the component's first row), the rows are
//   listed level by level; that list is cut into `parts` ranges of equal size; a row adjacent to a
//   row of an earlier part joins the separator.
//
// Two parts then meet along about one level set (a short cut through a mesh-like graph) instead of
// wherever the row numbering happens to split it, and no two rows of different part interiors are
// adjacent: with the interiors first and the separator last, a triangular sweep over the interiors
// runs in parallel, part by part, and only the separator waits (a one-level nested dissection,
// George 1973). Each interior and the separator list their rows in increasing index, so a sweep
// runs in the matrix's own order. Purely algebraic: O(nnz) per call, reads only the pattern.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <vector>

namespace mpslab {

struct RowPartition {
  // The interior rows of part 0, then of part 1, ..., then the separator, each in increasing index.
  std::vector<int> rows;
  // size parts + 1: the interior of part b is rows[part_start[b] .. part_start[b + 1]), the
  // separator rows[part_start[parts] .. rows.size()).
  std::vector<int> part_start;
  int parts() const { return static_cast<int>(part_start.size()) - 1; }
};

// The part count clamped to 1 .. max(1, n), with partition.rows sized n; one part is set here as
// the identity (every row in index order, no separator). Shared by the partitions.
int clamp_parts(int n, int parts, RowPartition& partition);

// parts == 1 gives the identity (every row in one part, in index order, no separator). A is read as
// a graph only (its pattern must be structurally symmetric; values are ignored).
void partition_by_level_sets(const SparseMatrix& A, int parts, RowPartition& partition);

// B = P A P^T in the sweep order `rows` (a permutation of 0 .. n-1): row `at` of B is row rows[at]
// of A, with column k of A moved to the position of k in `rows`. Each row of B lists the columns
// before `at` first, then the diagonal, then the columns after it, each group in A's entry order
// (B is then split at its diagonal, as block_incomplete_cholesky.hpp reads it in place; a row of
// A with increasing columns stays nearly increasing). O(nnz), OpenMP-parallel over rows. In that
// order the parts are contiguous ranges of rows, so a solver that works on B gives each thread one
// block of memory for every vector and the matrix.
void permute_symmetrically(const SparseMatrix& A, const std::vector<int>& rows, SparseMatrix& B);

// The partition of B above: the same part sizes, rows in index order.
RowPartition contiguous(const RowPartition& partition);

} // namespace mpslab
