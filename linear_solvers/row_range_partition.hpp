// Partition of the unknowns of a sparse matrix into `parts` ranges of rows in an order (their own,
// or one given), with a separator (a one-level nested dissection, George 1973, with that order as
// the ordering; the level-set variant it falls back to is in level_set_partition.hpp):
//
//   part b is rows cut_b .. cut_{b+1} - 1; row i of part b joins the separator when it has a column
//   below cut_b (it is adjacent to a row of an earlier part), i.e. when lowest_i < cut_b with
//   lowest_i the smallest column of row i; the cuts are set first so that the parts hold equal
//   numbers of matrix entries, then (until the separator's entries repeat, at most 4 passes) so
//   that every part's interior (the rows left once the separator rows are taken out) holds 1 /
//   parts of the entries, part 0's less the separator's, which part 0's thread sweeps and owns
//   in the CG (team_cg.hpp): the entries are the work of the products and the sweeps, and the
//   PPE's rows differ in them (a wall or surface row has fewer neighbours than an inner fluid
//   row).
//
// For a pattern that is structurally symmetric no two interiors are then adjacent, as for the
// level sets. It needs no serial search: one parallel pass finds lowest_i, and each pass of the
// cuts takes O(n). Its separator is short when the order is spatially coherent. The PPE's row
// numbering is (the particle order: rows of the initial fluid column, which the flow deforms but
// does not shuffle), and its lattice order (ppe_system.hpp order_in_lattice) more so, with ranges
// that are horizontal slabs of the domain: on 2 threads in the textbook dam break, 75 separator
// rows of 3,833 against 260 in the row numbering. An order without such coherence gives a large
// separator, which runs on one thread: partition_for_sweeps then uses the level sets.
#pragma once

#include "linear_solvers/level_set_partition.hpp"
#include "linear_solvers/linear_solver.hpp"

#include <span>

namespace mpslab {

// The row-range partition above; returns its number of separator rows. parts == 1 gives the
// identity (no separator).
// With an order (a permutation of the rows; empty: the row numbering), the ranges are ranges of
// positions in it, and each part's rows (and the separator's) are listed in its order; a vector
// that is not a permutation of 0 .. n - 1 throws std::invalid_argument.
int partition_by_row_ranges(const SparseMatrix& A, int parts, RowPartition& partition,
                            std::span<const int> order = {});

// The partition the block DIC sweeps on: the row ranges when at most `max_separator_share` of the
// rows are in their separator, else the breadth-first level sets. Returns true for the ranges.
// The level sets ignore the order.
bool partition_for_sweeps(const SparseMatrix& A, int parts, RowPartition& partition,
                          double max_separator_share = 0.125, std::span<const int> order = {});

} // namespace mpslab
