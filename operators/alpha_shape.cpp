// CGAL lives in this translation unit only (its -frounding-math stays out of the hot loops).
#include "operators/alpha_shape.hpp"

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cstddef>
#include <utility>

namespace mpslab {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexWithIndex = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
using AlphaVertex = CGAL::Alpha_shape_vertex_base_2<Kernel, VertexWithIndex>;
using AlphaFace = CGAL::Alpha_shape_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<AlphaVertex, AlphaFace>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using AlphaShape = CGAL::Alpha_shape_2<Delaunay>;

AlphaShape make_shape(std::span<const Vec<2>> points, double alpha_radius) {
  std::vector<std::pair<Kernel::Point_2, std::size_t>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(Kernel::Point_2(points[i].x(), points[i].y()), i);
  Delaunay dt;
  dt.insert(input.begin(), input.end());
  return AlphaShape(dt, alpha_radius * alpha_radius, AlphaShape::REGULARIZED);
}

} // namespace

std::vector<char> alpha_shape_boundary(std::span<const Vec<2>> points, double alpha_radius) {
  std::vector<char> boundary(points.size(), 1);
  if (points.size() < 3)
    return boundary;
  const AlphaShape shape = make_shape(points, alpha_radius);
  for (auto v = shape.finite_vertices_begin(); v != shape.finite_vertices_end(); ++v)
    boundary[v->info()] = shape.classify(v) != AlphaShape::INTERIOR;
  return boundary;
}

double alpha_shape_area(std::span<const Vec<2>> points, double alpha_radius) {
  if (points.size() < 3)
    return 0.0;
  const AlphaShape shape = make_shape(points, alpha_radius);
  double area = 0.0;
  for (auto f = shape.finite_faces_begin(); f != shape.finite_faces_end(); ++f)
    if (shape.classify(f) == AlphaShape::INTERIOR)
      area += std::abs(shape.triangle(f).area());
  return area;
}

} // namespace mpslab
