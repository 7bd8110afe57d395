// Partition of the unknowns of a sparse matrix into `parts` ranges of rows in their own order, with
// a separator (a one-level nested dissection, George 1973, with the row numbering as the ordering;
// the level-set variant it falls back to is in level_set_partition.hpp):
//
//   part b is rows cut_b .. cut_{b+1} - 1; row i of part b joins the separator when it has a column
//   below cut_b (it is adjacent to a row of an earlier part), i.e. when lowest_i < cut_b with
//   lowest_i the smallest column of row i; the cuts are set twice, first equal, then so that the
//   interiors (the rows left once the separator rows are taken out) are equal.
//
// For a pattern that is structurally symmetric no two interiors are then adjacent, as for the
// level sets. It needs no serial search: one parallel pass finds lowest_i, and the cuts take O(n).
// Its separator is short when the numbering is spatially coherent, as the PPE's is (the unknowns
// are numbered in particle order, and the particles in their generation order: rows of the initial
// fluid column, which the flow deforms but does not shuffle). A numbering without such order gives
// a large separator, which runs on one thread: partition_for_sweeps then uses the level sets.
#pragma once

#include "linear_solvers/level_set_partition.hpp"
#include "linear_solvers/linear_solver.hpp"

namespace mpslab {

// The row-range partition above; returns its number of separator rows. parts == 1 gives the
// identity (no separator).
int partition_by_row_ranges(const SparseMatrix& A, int parts, RowPartition& partition);

// The partition the block DIC sweeps on: the row ranges when at most `max_separator_share` of the
// rows are in their separator, else the breadth-first level sets. Returns true for the ranges.
bool partition_for_sweeps(const SparseMatrix& A, int parts, RowPartition& partition,
                          double max_separator_share = 0.125);

} // namespace mpslab
