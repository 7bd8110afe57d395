#include "experiments/src/step_settings.hpp"

namespace mpslab {
namespace {

// The policy of this name, with its parameters as the config set them (PoliciesConfig::parameters
// holds every parameterised policy; the others have nothing to set).
template <class Variant>
Variant choose(std::string_view axis, const std::string& name, const PoliciesConfig& p) {
  Variant chosen = policy_from_name_or_throw<Variant>(axis, name);
  std::visit(
      [&](auto& policy) {
        using P = std::remove_cvref_t<decltype(policy)>;
        if constexpr (configured_policy<P>)
          policy = std::get<P>(p.parameters);
      },
      chosen);
  return chosen;
}

} // namespace

MpsSettings mps_settings(const RunConfig& c, double wall_thickness) {
  const PoliciesConfig& p = c.policies;
  MpsSettings s;
  OperatorPolicies& ops = s.operators;
  ops.radius = choose<RadiusPolicy>("radius", p.radius, p);
  ops.weight = choose<WeightPolicy>("weight", p.weight, p);
  ops.gradient = choose<GradientPolicy>("gradient", p.gradient, p);
  ops.divergence = choose<DivergencePolicy>("divergence", p.divergence, p);
  ops.laplacian = choose<LaplacianPolicy>("laplacian", p.laplacian, p);
  ops.free_surface = choose<FreeSurfacePolicy>("free_surface", p.free_surface, p);
  ops.neighbours = NeighbourParams{p.re_n, p.re_lap, c.particles.l0};
  s.neighbour_skin = p.neighbour_skin;
  s.constraint = choose<ConstraintPolicy>("constraint", p.constraint, p);
  s.collision = choose<CollisionPolicy>("collision", p.collision, p);
  s.ppe_density = choose<PpeDensityPolicy>("ppe_density", p.ppe_density, p);
  s.negative_pressure = choose<NegativePressurePolicy>("negative_pressure", p.negative_pressure, p);
  s.surface_pressure = choose<SurfacePressurePolicy>("surface_pressure", p.surface_pressure, p);
  s.escape = choose<EscapePolicy>("escape", p.escape, p);
  s.soil_pressure = choose<SoilPressurePolicy>("soil_pressure", p.soil_pressure, p);
  s.soil_boundary = choose<SoilBoundaryPolicy>("soil_boundary", p.soil_boundary, p);
  s.shifting = choose<ShiftingPolicy>("shifting", p.shifting, p);
  s.wall_penetration = choose<WallPenetrationPolicy>("wall_penetration", p.wall_penetration, p);

  s.solver.name = c.solver.name;
  s.solver.tolerance = c.solver.tolerance;
  s.solver.max_iterations = c.solver.max_iterations;
  s.solver.petsc_options = c.solver.petsc_options;
  s.warm_start = c.solver.warm_start;
  s.stop_on_solver_failure = c.solver.on_failure == "stop";
  s.fluid_viscosity = c.fluid.viscosity;
  s.soil_viscosity = c.soil.viscosity;
  s.gravity = c.gravity;
  s.tank = TankBounds{c.geometry.tank_width, c.geometry.tank_height, wall_thickness,
                      c.geometry.domain_margin};
  return s;
}

} // namespace mpslab
