// A synthetic EMPS-like pressure system with a dry pile of large grains (the situation of the
// seed comparison's non-uniform model just after the release), deterministic for a given seed (GSL
// mt19937): a water column of unit particles (jittered lattice, its top and right rows Dirichlet, p
// = 0), a floor and side walls three layers thick (unknowns where they have a water or grain
// neighbour, else dummies that drop out), and on the floor beside the column a dry pyramid of
// grains of size `grain` (rows of 4, 3, 2, 1) with three Dirichlet particles above its top. Pairs
// within the averaged radius R_ij = 2.1 (L_i + L_j) / 2, kernel w = R / r - 1, and the
// size-weighted EMPS row
//   a_ij = -(L_j / L_i) w_ij,   a_ii = sum_j (L_j / L_i) w_ij   (Dirichlet neighbours included),
// so diag(L_i^2) A is symmetric (row_symmetrisation.hpp). The pile and its walls are grounded
// only by the three Dirichlet particles: a weakly tied region, as in the dumped seed steps.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <vector>

namespace mpslab::test {

struct DryPileSystem {
  SparseMatrix A;
  Eigen::VectorXd b;
  int grains = 0;
};

inline DryPileSystem make_dry_pile_system(double grain = 5.0, unsigned long seed = 1) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  auto jitter = [&] { return 0.1 * (2.0 * gsl_rng_uniform(rng.get()) - 1.0); };
  enum Kind { water, wall, soil, dirichlet };
  struct Point {
    double x, y, size;
    Kind kind;
  };
  const int width = 60, height = 24, column = 20, layers = 3;
  std::vector<Point> points;
  for (int y = -layers; y < height; ++y)
    for (int x = -layers; x < width + layers; ++x)
      if (y < 0 || x < 0 || x >= width)
        points.push_back({double(x), double(y), 1.0, wall});
      else if (x < column && y < column)
        points.push_back({x + jitter(), y + jitter(), 1.0,
                          y == column - 1 || x == column - 1 ? dirichlet : water});
  const double centre = column + (width - column) / 2.0, rise = grain * std::sqrt(3.0) / 2.0;
  const int rows[] = {4, 3, 2, 1};
  for (int k = 0; k < 4; ++k)
    for (int m = 0; m < rows[k]; ++m)
      points.push_back(
          {centre + (m - (rows[k] - 1) / 2.0) * grain, grain / 2.0 - 0.5 + k * rise, grain, soil});
  for (int dx = -1; dx <= 1; ++dx)
    points.push_back({centre + dx, 3.0 * rise + grain - 0.5 + 0.5, 1.0, dirichlet});

  const std::size_t n = points.size();
  auto weight = [&](std::size_t i, std::size_t j) {
    const double r = std::hypot(points[i].x - points[j].x, points[i].y - points[j].y);
    const double R = 2.1 * (points[i].size + points[j].size) / 2.0;
    return r < R && r > 0.0 ? R / r - 1.0 : 0.0;
  };
  // Walls are unknowns next to water or a grain; other walls are dummies.
  std::vector<int> row(n, -1);
  int m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool unknown = points[i].kind == water || points[i].kind == soil;
    for (std::size_t j = 0; j < n && points[i].kind == wall && !unknown; ++j)
      unknown = points[j].kind != wall && weight(i, j) > 0.0;
    if (unknown)
      row[i] = m++;
  }
  DryPileSystem system;
  system.b = Eigen::VectorXd::Zero(m);
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t i = 0; i < n; ++i) {
    if (row[i] < 0)
      continue;
    double diagonal = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double w = weight(i, j);
      const bool counted = row[j] >= 0 || points[j].kind == dirichlet;
      if (w == 0.0 || !counted)
        continue;
      const double a = points[j].size / points[i].size * w;
      diagonal += a;
      if (row[j] >= 0)
        entries.emplace_back(row[i], row[j], -a);
    }
    entries.emplace_back(row[i], row[i], diagonal);
    if (points[i].kind != wall)
      system.b[row[i]] = 2.0 * gsl_rng_uniform(rng.get()) - 1.0;
    system.grains += points[i].kind == soil;
  }
  system.A.resize(m, m);
  system.A.setFromTriplets(entries.begin(), entries.end());
  system.A.makeCompressed();
  return system;
}

} // namespace mpslab::test
