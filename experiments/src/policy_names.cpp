#include "experiments/src/policy_names.hpp"

#include "linear_solvers/linear_solver.hpp"
#include "methods/step_policies.hpp"
#include "operators/policies.hpp"

#include <algorithm>
#include <utility>

namespace mpslab {
namespace {

template <class P>
std::vector<std::string> parameter_lines() {
  std::vector<std::string> lines;
  for_each_parameter<P>([&](const PolicyParameter<P>& p) {
    lines.push_back(std::string(p.key) + " = " + parameter_value_text(p.default_value()) + " (" +
                    admissible_range(p) + "): " + std::string(p.doc));
  });
  return lines;
}

template <class Variant>
CatalogueAxis axis_of(std::string name) {
  CatalogueAxis axis{std::move(name), {}};
  [&]<std::size_t... k>(std::index_sequence<k...>) {
    (axis.entries.push_back({std::string(std::variant_alternative_t<k, Variant>::name),
                             std::string(std::variant_alternative_t<k, Variant>::description),
                             parameter_lines<std::variant_alternative_t<k, Variant>>()}),
     ...);
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
  return axis;
}

} // namespace

std::vector<CatalogueAxis> policy_catalogue() {
  std::vector<CatalogueAxis> axes;
  axes.push_back(axis_of<RadiusPolicy>("radius"));
  axes.push_back(axis_of<WeightPolicy>("weight"));
  axes.push_back(axis_of<GradientPolicy>("gradient"));
  axes.push_back(axis_of<DivergencePolicy>("divergence"));
  axes.push_back(axis_of<LaplacianPolicy>("laplacian"));
  axes.push_back(axis_of<FreeSurfacePolicy>("free_surface"));
  axes.push_back(axis_of<ConstraintPolicy>("constraint"));
  axes.push_back(axis_of<CollisionPolicy>("collision"));
  axes.push_back(axis_of<PpeDensityPolicy>("ppe_density"));
  axes.push_back(axis_of<NegativePressurePolicy>("negative_pressure"));
  axes.push_back(axis_of<SurfacePressurePolicy>("surface_pressure"));
  axes.push_back(axis_of<SoilPressurePolicy>("soil_pressure"));
  axes.push_back(axis_of<SoilBoundaryPolicy>("soil_boundary"));
  axes.push_back(axis_of<ShiftingPolicy>("shifting"));
  axes.push_back(axis_of<EscapePolicy>("escape"));
  axes.push_back(axis_of<WallPenetrationPolicy>("wall_penetration"));
  CatalogueAxis solvers{"solver", {}};
  for (const auto& info : linear_solver_list())
    solvers.entries.push_back(
        {info.name,
         info.description +
             (info.needs_symmetric       ? " [symmetric matrices only]"
              : info.needs_symmetrisable ? " [symmetric or row-scaled symmetric matrices only]"
                                         : "") +
             " (method = " + info.method + ", preconditioner = " + info.preconditioner + ")"});
  axes.push_back(std::move(solvers));
  return axes;
}

std::vector<std::string> policy_names(std::string_view axis) {
  for (const auto& a : policy_catalogue())
    if (a.axis == axis) {
      std::vector<std::string> names;
      for (const auto& e : a.entries)
        names.push_back(e.name);
      return names;
    }
  return {};
}

namespace {

std::vector<std::string> unique_in_order(std::string LinearSolverInfo::*field) {
  std::vector<std::string> out;
  for (const auto& info : linear_solver_list())
    if (std::find(out.begin(), out.end(), info.*field) == out.end())
      out.push_back(info.*field);
  return out;
}

} // namespace

std::vector<std::string> solver_methods() {
  return unique_in_order(&LinearSolverInfo::method);
}

std::vector<std::string> solver_preconditioners() {
  return unique_in_order(&LinearSolverInfo::preconditioner);
}

} // namespace mpslab
