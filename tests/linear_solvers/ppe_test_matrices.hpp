// Test matrices shaped like MPS pressure Poisson equations, deterministic for a given seed (GSL
// mt19937):
//   classic: a 2D 5-point Laplacian with random symmetric edge coefficients on an irregular mask,
//   cells outside the
//            mask acting as homogeneous Dirichlet neighbours, and some Dirichlet rows (identity
//            rows whose columns are eliminated from the other rows). Symmetric positive definite.
//   emps:    the same graph with size-weighted edges w_ij = (L_j / L_i) k_ij (w_ij != w_ji) and
//   each row multiplied
//            by its own positive factor c_i (the per-row EMPS normalisation); Dirichlet columns are
//            kept, as in an assembled EMPS PPE. Non-symmetric in the values, symmetric in the
//            pattern; a non-singular M-matrix.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <vector>

namespace mpslab::test {

struct PpeTestSystem {
  SparseMatrix A;
  MatrixSymmetry symmetry;
};

enum class PpeKind { classic, emps };

inline PpeTestSystem make_ppe_test_matrix(PpeKind kind, int nx, int ny, unsigned long seed,
                                          double dirichlet_fraction = 0.1) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * gsl_rng_uniform(rng.get()); };

  // Irregular mask: an ellipse with a notch and random holes.
  std::vector<int> index(static_cast<std::size_t>(nx * ny), -1);
  int n = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) / nx - 0.5, y = (j + 0.5) / ny - 0.5;
      const bool in_ellipse = x * x / 0.25 + y * y / 0.2 < 1.0;
      const bool in_notch = x > 0.1 && std::abs(y) < 0.08;
      if (in_ellipse && !in_notch && gsl_rng_uniform(rng.get()) > 0.05)
        index[static_cast<std::size_t>(j * nx + i)] = n++;
    }
  std::vector<bool> dirichlet(static_cast<std::size_t>(n));
  std::vector<double> size(static_cast<std::size_t>(n)), row_factor(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    dirichlet[static_cast<std::size_t>(k)] = gsl_rng_uniform(rng.get()) < dirichlet_fraction;
    size[static_cast<std::size_t>(k)] = uniform(0.5, 2.0);
    row_factor[static_cast<std::size_t>(k)] = uniform(0.3, 3.0);
  }
  // Symmetric edge coefficients: one per (cell, +x) and (cell, +y) edge.
  std::vector<double> kx(static_cast<std::size_t>(nx * ny)), ky(static_cast<std::size_t>(nx * ny));
  for (auto& k : kx)
    k = uniform(0.5, 2.0);
  for (auto& k : ky)
    k = uniform(0.5, 2.0);
  auto edge = [&](int i, int j, int di, int dj) {
    if (di == 1)
      return kx[static_cast<std::size_t>(j * nx + i)];
    if (di == -1)
      return kx[static_cast<std::size_t>(j * nx + i - 1)];
    if (dj == 1)
      return ky[static_cast<std::size_t>(j * nx + i)];
    return ky[static_cast<std::size_t>((j - 1) * nx + i)];
  };

  std::vector<Eigen::Triplet<double, int>> triplets;
  const int offsets[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int row = index[static_cast<std::size_t>(j * nx + i)];
      if (row < 0)
        continue;
      if (dirichlet[static_cast<std::size_t>(row)]) {
        triplets.emplace_back(row, row, 1.0);
        continue;
      }
      const double c = kind == PpeKind::emps ? row_factor[static_cast<std::size_t>(row)] : 1.0;
      double diagonal = 0.0;
      for (const auto& d : offsets) {
        const int ii = i + d[0], jj = j + d[1];
        const bool inside = ii >= 0 && ii < nx && jj >= 0 && jj < ny;
        const int col = inside ? index[static_cast<std::size_t>(jj * nx + ii)] : -1;
        double w = inside ? edge(i, j, d[0], d[1]) : 1.0;
        if (kind == PpeKind::emps && col >= 0)
          w *= size[static_cast<std::size_t>(col)] / size[static_cast<std::size_t>(row)];
        diagonal += w;
        if (col < 0)
          continue; // outside the mask: a homogeneous Dirichlet neighbour
        if (kind == PpeKind::classic && dirichlet[static_cast<std::size_t>(col)])
          continue; // eliminated
        triplets.emplace_back(row, col, -c * w);
      }
      triplets.emplace_back(row, row, c * diagonal);
    }
  PpeTestSystem system{SparseMatrix(n, n), kind == PpeKind::classic ? MatrixSymmetry::symmetric
                                                                    : MatrixSymmetry::general};
  system.A.setFromTriplets(triplets.begin(), triplets.end());
  system.A.makeCompressed();
  return system;
}

inline Eigen::VectorXd random_vector(int n, unsigned long seed) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i)
    v[i] = 2.0 * gsl_rng_uniform(rng.get()) - 1.0;
  return v;
}

} // namespace mpslab::test
