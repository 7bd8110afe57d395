// The pressure Poisson equation of one step (docs/method.md section 3), assembled in place as CSR
// from the stored pairs.
//
// For an unknown particle i (fluid, soil or wall, not on the free surface; dummy particles never
// are), with the Laplacian row coefficient c_i, the pair density factor f_ij and the constraint
// source s_i, and the Laplacian policy's pair weight a_ij (laplacian.hpp: w_lap_ij, or
// w_lap_ij / r_ij^2):
//   c_i sum_j a_ij f_ij (p_j - p_i) - (alpha / dt^2) p_i = s_i
// is stored divided by -c_i, i.e. row i of A p = b is
//   A_ii = sum_j a_ij f_ij + alpha / (c_i dt^2),   A_ij = -a_ij f_ij (j unknown),   b_i =
//   -s_i / c_i,
// summing over non-dummy neighbours; surface neighbours are Dirichlet p = 0 and drop out of the
// row. Under the `interface` surface condition (surface_pressure.hpp) a surface particle is an
// unknown whose row carries the ghost boundary term, A_ii = sum_j a_ij f_ij + m_i / d_i, no alpha
// term, and the source at n_i = n0_i (source(i, true)). A pair of a fluid row with a solid face
// (face[j], soil_boundary.hpp) is left out: no flux across the face. Dividing by c_i changes no
// solution and keeps the classic matrix symmetric even where soil particles have their own c_i.
#pragma once

#include "linear_solvers/linear_solver.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/particle_loop.hpp"

#include <Eigen/Core>

#include <span>
#include <utility>
#include <vector>

namespace mpslab {

struct PpeSystem {
  SparseMatrix A;
  Eigen::VectorXd b;
  Eigen::VectorXd x;              // the solution (and the warm start on entry)
  std::vector<int> row_of;        // particle -> row, -1 if not an unknown
  std::vector<int> particle_of;   // row -> particle
  std::vector<int> lattice_order; // the rows in the lattice order of their particles
  MatrixSymmetry symmetry = MatrixSymmetry::general;
};

// The order of a list of particles (indices into the cloud) sorted stably in the lattice order of
// their positions, as positions in the list (order[k] is the k-th in lattice order): by rows
// of bins of height h = the smallest diameter among them, bottom-up, and by bins of width h left to
// right within a row (at most 4 n + 16 bins an axis, so a far particle coarsens the bins instead
// of making O(extent / h) of them). That is the natural ordering of a grid for the incomplete
// Cholesky preconditioners, which need fewer iterations in it than in the particle order once the
// flow has deformed the particles' rows, and row ranges in it are horizontal slabs of the domain
// with short cuts between them (row_range_partition.hpp).
template <int D>
std::vector<int> order_in_lattice(const ParticleCloud<D>& cloud, std::span<const int> particles);

// A pair that enters row i: a Laplacian neighbour, not dummy, and not a solid face seen from a
// fluid row (face empty: no faces).
template <int D>
bool ppe_pair_counted(const ParticleCloud<D>& cloud, std::span<const char> face, std::size_t i,
                      const NeighbourPair<D>& pair) {
  if (!(pair.w_lap > 0.0) || cloud.kind[pair.j] == ParticleKind::dummy)
    return false;
  return face.empty() || !face[pair.j] || cloud.kind[i] != ParticleKind::fluid;
}

// Decides the unknowns: not dummy, not on the surface (unless surface_unknowns, and then not a
// solid face), and with at least one counted pair; numbers them in particle order (so that each row
// is assembled sorted from the pairs, which come in increasing j) and lists the rows in the lattice
// order of their particles (order_in_lattice) for the solvers that order their preconditioner.
template <int D>
void number_ppe_unknowns(const ParticleCloud<D>& cloud, const NeighbourList<D>& list,
                         std::span<const char> surface, std::span<const char> face,
                         bool surface_unknowns, PpeSystem& system);

// Fills A and b. weight(pair) gives a_ij, source(i, at_reference) s_i (with n_i = n0_i when
// at_reference), diagonal the alpha / dt^2 term, factor(i, j) the pair density factor, face the
// solid faces (or empty), interface the particles whose row is the interface condition (or empty:
// none).
template <int D, class Weight, class Source, class Factor>
void assemble_ppe(const ParticleCloud<D>& cloud, const NeighbourList<D>& list,
                  std::span<const double> c, const Weight& weight, double diagonal,
                  const Source& source, const Factor& factor, std::span<const char> face,
                  std::span<const char> interface, PpeSystem& system) {
  const auto& row_of = system.row_of;
  const std::size_t m = system.particle_of.size();
  std::vector<int> outer(m + 1, 0);
  for_each_particle(m, [&](std::size_t row) {
    int count = 1;
    const std::size_t i = system.particle_of[row];
    for (const auto& pair : list.of(i))
      count += ppe_pair_counted(cloud, face, i, pair) && row_of[pair.j] >= 0;
    outer[row + 1] = count;
  });
  for (std::size_t row = 0; row < m; ++row)
    outer[row + 1] += outer[row];
  SparseMatrix& A = system.A;
  A.resize(static_cast<int>(m), static_cast<int>(m));
  A.resizeNonZeros(outer[m]);
  std::copy(outer.begin(), outer.end(), A.outerIndexPtr());
  system.b.resize(static_cast<Eigen::Index>(m));
  int* inner = A.innerIndexPtr();
  double* value = A.valuePtr();
  for_each_particle(m, [&](std::size_t row) {
    // The pairs come in increasing j (neighbour_search.hpp) and rows are numbered in particle
    // order, so the columns are written sorted with the diagonal in its place; a list in another
    // order is sorted row by row.
    const std::size_t i = system.particle_of[row];
    const bool boundary_row = !interface.empty() && interface[i];
    double diag = boundary_row ? 0.0 : diagonal / c[i];
    Vec<D> moment = Vec<D>::Zero(); // sum_j a_ij f_ij r_ij, for a boundary row
    int at = outer[row], diagonal_at = -1, last = -1;
    bool sorted = true;
    for (const auto& pair : list.of(i)) {
      if (!ppe_pair_counted(cloud, face, i, pair))
        continue;
      const double a = weight(pair) * factor(i, static_cast<std::size_t>(pair.j));
      diag += a;
      if (boundary_row)
        moment += a * pair.r;
      const int col = row_of[pair.j];
      if (col < 0)
        continue;
      if (diagonal_at < 0 && col > static_cast<int>(row)) {
        diagonal_at = at++;
        last = std::max(last, static_cast<int>(row));
      }
      sorted = sorted && col > last;
      last = col;
      inner[at] = col;
      value[at] = -a;
      ++at;
    }
    if (diagonal_at < 0)
      diagonal_at = at;
    if (boundary_row)
      diag += moment.norm() / (0.5 * cloud.diameter[i]);
    inner[diagonal_at] = static_cast<int>(row);
    value[diagonal_at] = diag;
    if (!sorted)
      sort_row(inner + outer[row], value + outer[row], outer[row + 1] - outer[row]);
    system.b[static_cast<Eigen::Index>(row)] = -source(i, boundary_row) / c[i];
  });
}

} // namespace mpslab
