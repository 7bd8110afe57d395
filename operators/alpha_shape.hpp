// Geometric free-surface reference and fluid area: the 2D alpha shape of a point cloud (CGAL,
// regularized mode).
//
// A point is on the boundary when the alpha shape does not hold it as an interior vertex (regular,
// singular or exterior vertices: the last are isolated splashes). The area is the sum of the
// interior triangles. alpha_radius is the radius of the empty disc (CGAL's alpha is its square); on
// a square lattice of spacing l0 every Delaunay circumradius is l0 / sqrt(2), so any alpha_radius
// above 0.71 l0 fills a perfect block. Edelsbrunner, Kirkpatrick & Seidel (1983), IEEE Trans. Inf.
// Theory 29:551; CGAL 2D Alpha Shapes package.
#pragma once

#include "operators/vec.hpp"

#include <span>
#include <vector>

namespace mpslab {

std::vector<char> alpha_shape_boundary(std::span<const Vec<2>> points, double alpha_radius);
double alpha_shape_area(std::span<const Vec<2>> points, double alpha_radius);

} // namespace mpslab
