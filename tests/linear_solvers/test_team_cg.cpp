// The CG iteration of pcg_block_mic (team_cg.hpp) and its overlapped preconditioner sweeps
// (block_incomplete_cholesky.hpp sweep_in_team): the overlapped sweeps give one thread's z and r.z
// bit for bit, in place and in the copy; a team with fewer threads than blocks still solves; and
// repeated 2-thread solves are bit-identical (the sweeps' flags leave no race).
#include "linear_solvers/block_incomplete_cholesky.hpp"
#include "linear_solvers/row_range_partition.hpp"
#include "linear_solvers/team_cg.hpp"
#include "tests/linear_solvers/ppe_test_matrices.hpp"

#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <omp.h>

using namespace mpslab;
using namespace mpslab::test;

namespace {

constexpr double omega = 0.95;

// CG from zero to 1e-10 ||b|| on A in the partition's sweep order.
struct Solved {
  Eigen::VectorXd x;
  int iterations;
};
Solved solve(const SparseMatrix& A, const BlockIncompleteCholesky& M, const Eigen::VectorXd& b) {
  const Eigen::Index n = b.size();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), r = b, z(n), p(n), q(n);
  const int iterations = team_cg(A, M, nullptr, {x.data(), r.data(), z.data(), p.data(), q.data()},
                                 1e-10 * b.norm(), 1000);
  return {x, iterations};
}

// A and b in the sweep order of `blocks` row ranges, with the block DIC of that order.
struct Swept {
  RowPartition partition; // of A
  SparseMatrix B;         // P A P^T
  Eigen::VectorXd b;      // P b
  BlockIncompleteCholesky M;
};
void sweep_order(const SparseMatrix& A, const Eigen::VectorXd& b, int blocks, Swept& out) {
  partition_for_sweeps(A, blocks, out.partition);
  permute_symmetrically(A, out.partition.rows, out.B);
  out.b.resize(b.size());
  for (Eigen::Index at = 0; at < b.size(); ++at)
    out.b[at] = b[out.partition.rows[static_cast<std::size_t>(at)]];
  out.M.factorise(out.B, contiguous(out.partition), omega);
}

} // namespace

TEST_CASE("block DIC: the overlapped sweeps give one thread's z bit for bit", "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 9);
  const int n = static_cast<int>(system.A.rows());
  const int blocks = GENERATE(2, 3, 4);
  RowPartition partition;
  partition_for_sweeps(system.A, blocks, partition);
  SparseMatrix B;
  permute_symmetrically(system.A, partition.rows, B);
  const Eigen::VectorXd r = random_vector(n, 13);
  // In place (B in the sweep order, contiguous parts) and in the copy (A with the partition).
  for (const bool in_place : {true, false}) {
    BlockIncompleteCholesky M;
    if (in_place)
      M.factorise(B, contiguous(partition), omega);
    else
      M.factorise(system.A, partition, omega);
    // One thread (apply inside a parallel region: no nesting) sweeps every block, then the
    // separator, then every block backward, with nothing to overlap.
    Eigen::VectorXd one_thread(n), team(n);
    double rz_one = 0.0;
#pragma omp parallel num_threads(2)
    {
      if (omp_get_thread_num() == 0)
        rz_one = M.apply(r.data(), one_thread.data());
    }
    INFO(blocks << " blocks, " << (in_place ? "in place" : "copy"));
    CHECK(M.apply(r.data(), team.data()) == rz_one);
    CHECK(team == one_thread);
  }
}

TEST_CASE("team_cg: fewer threads than blocks, and repeated 2-thread solves bit for bit",
          "[linear_solvers]") {
  const auto system = make_ppe_test_matrix(PpeKind::classic, 40, 30, 4);
  const int n = static_cast<int>(system.A.rows());
  const Eigen::VectorXd b = random_vector(n, 21);
  Eigen::SparseLU<SparseMatrix> lu(system.A);
  const Eigen::VectorXd exact = lu.solve(b);
  Swept three;
  sweep_order(system.A, b, 3, three);
  auto check = [&](const Solved& s) {
    Eigen::VectorXd x(n);
    for (int at = 0; at < n; ++at)
      x[three.partition.rows[at]] = s.x[at];
    CHECK((system.A * x - b).norm() <= 1e-10 * b.norm() * (1.0 + 1e-6));
    CHECK((x - exact).norm() <= 1e-6 * exact.norm());
  };
  const Solved own_team = solve(three.B, three.M, three.b); // 3 threads for 3 blocks
  check(own_team);
  // Inside a parallel region (no nesting) team_cg's region has one thread for the 3 blocks.
  Solved one_thread{};
#pragma omp parallel num_threads(2)
  {
    if (omp_get_thread_num() == 0)
      one_thread = solve(three.B, three.M, three.b);
  }
  check(one_thread);
  CHECK(std::abs(one_thread.iterations - own_team.iterations) <= 1); // dot products' round-off
  // 2 blocks on 2 threads, ten times: the same bits every time.
  Swept two;
  sweep_order(system.A, b, 2, two);
  const Solved first = solve(two.B, two.M, two.b);
  for (int k = 0; k < 10; ++k) {
    const Solved again = solve(two.B, two.M, two.b);
    REQUIRE(again.iterations == first.iterations);
    REQUIRE(again.x == first.x);
  }
}
