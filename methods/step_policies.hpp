// The MPS step's own policy axes (docs/method.md section 3), one std::variant each, chosen by name
// like the operator axes (operators/policies.hpp): constraint, collision, density in the PPE,
// negative pressure, where the surface holds p = 0, escaped particles, how soil enters the PPE, how
// a surface grain bounds the fluid, particle shifting, fluid that passes a wall's first row.
#pragma once

#include "methods/collision.hpp"
#include "methods/density_constraint.hpp"
#include "methods/divergence_constraint.hpp"
#include "methods/mixed_constraint.hpp"
#include "methods/particle_shifting.hpp"
#include "methods/ppe_density.hpp"
#include "methods/soil_boundary.hpp"
#include "methods/soil_pressure.hpp"
#include "methods/surface_pressure.hpp"
#include "methods/wall_penetration.hpp"

#include <string_view>
#include <variant>

namespace mpslab {

// Negative pressures: clamped to zero after the solve (textbook sample code), or kept.
struct ClampNegativePressure {
  static constexpr std::string_view name = "clamp";
  static constexpr std::string_view description = "negative pressures set to zero after the solve";
  static constexpr bool clamp = true;
};
struct KeepNegativePressure {
  static constexpr std::string_view name = "keep";
  static constexpr std::string_view description = "negative pressures kept";
  static constexpr bool clamp = false;
};

// Particles leaving the domain over the open top: removed and counted, or a fault.
struct RemoveEscaped {
  static constexpr std::string_view name = "remove";
  static constexpr std::string_view description =
      "particles leaving the domain are removed and counted";
  static constexpr bool fault = false;
};
struct EscapeIsError {
  static constexpr std::string_view name = "error";
  static constexpr std::string_view description = "a particle leaving the domain stops the run";
  static constexpr bool fault = true;
};

using ConstraintPolicy = std::variant<DensityConstraint, DivergenceConstraint, MixedConstraint>;
using CollisionPolicy = std::variant<TextbookCollision, NoCollision>;
using PpeDensityPolicy = std::variant<PairAverageDensity, PerRowDensity>;
using NegativePressurePolicy = std::variant<ClampNegativePressure, KeepNegativePressure>;
using SurfacePressurePolicy = std::variant<ParticleSurfacePressure, InterfaceSurfacePressure>;
using EscapePolicy = std::variant<RemoveEscaped, EscapeIsError>;
using SoilPressurePolicy = std::variant<PorePressureSoil, PoreHeadSoil, MixtureSoil>;
using SoilBoundaryPolicy = std::variant<DirichletSoilBoundary, SolidFaceSoilBoundary>;
using ShiftingPolicy = std::variant<NoShifting, FickianShifting>;
using WallPenetrationPolicy = std::variant<WallPenetrationFault, WallReflection>;

} // namespace mpslab
