// The concept of each step axis (methods/step_policies.hpp), checked here for every alternative of
// its variant, as operators/policies.hpp does for the operator axes: a new policy that misses a
// member fails to compile with the axis in the message. Every policy has a static name and
// description (the registry, operators/policy_registry.hpp); each axis adds what the step reads:
//   constraint         source(dt, n*, n0, div u*) and diagonal(dt) of the PPE, uses_divergence;
//   collision          apply(cloud, list, dt), the number of colliding pairs;
//   ppe_density        factor(rho, i, j), the density in front of pair ij, and symmetric;
//   negative_pressure  clamp;
//   surface_pressure   at_interface;
//   escape             fault;
//   soil_pressure      pore, head_form;
//   soil_boundary      solid_face;
//   shifting           active, and apply(cloud, list, ref, surface, l0) when active;
//   wall_penetration   reflects, and apply(cloud, tank, l0) when it does.
// The cloud and list members are checked in 2-D and 3-D.
#pragma once

#include "methods/step_policies.hpp"
#include "operators/policies.hpp"

#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>
#include <type_traits>

namespace mpslab {

template <class P>
concept NamedPolicy = requires {
  { P::name } -> std::convertible_to<std::string_view>;
  { P::description } -> std::convertible_to<std::string_view>;
};

template <class P>
concept ConstraintPolicyType = NamedPolicy<P> && requires(const P& p, double x) {
  { P::uses_divergence } -> std::convertible_to<bool>;
  { p.source(x, x, x, x) } -> std::convertible_to<double>;
  { p.diagonal(x) } -> std::convertible_to<double>;
};

template <class P, int D>
concept CollisionPolicyFor = requires(const P& p, ParticleCloud<D>& cloud,
                                      const NeighbourList<D>& list, double dt) {
  { p.apply(cloud, list, dt) } -> std::convertible_to<std::size_t>;
};

template <class P>
concept CollisionPolicyType =
    NamedPolicy<P> && CollisionPolicyFor<P, 2> && CollisionPolicyFor<P, 3>;

template <class P>
concept PpeDensityPolicyType = NamedPolicy<P> &&
    requires(std::span<const double> rho, std::size_t i) {
  { P::symmetric } -> std::convertible_to<bool>;
  { P::factor(rho, i, i) } -> std::convertible_to<double>;
};

template <class P>
concept NegativePressurePolicyType = NamedPolicy<P> && requires {
  { P::clamp } -> std::convertible_to<bool>;
};

template <class P>
concept SurfacePressurePolicyType = NamedPolicy<P> && requires {
  { P::at_interface } -> std::convertible_to<bool>;
};

template <class P>
concept EscapePolicyType = NamedPolicy<P> && requires {
  { P::fault } -> std::convertible_to<bool>;
};

template <class P>
concept SoilPressurePolicyType = NamedPolicy<P> && requires {
  { P::pore } -> std::convertible_to<bool>;
  { P::head_form } -> std::convertible_to<bool>;
};

template <class P>
concept SoilBoundaryPolicyType = NamedPolicy<P> && requires {
  { P::solid_face } -> std::convertible_to<bool>;
};

template <class P, int D>
concept ShiftingPolicyFor = requires(const P& p, ParticleCloud<D>& cloud,
                                     const NeighbourList<D>& list, const ReferenceValues& ref,
                                     std::span<const char> surface, double l0) {
  p.apply(cloud, list, ref, surface, l0);
};

template <class P>
concept ShiftingPolicyType = NamedPolicy<P> && requires {
  { P::active } -> std::convertible_to<bool>;
} &&(!P::active || (ShiftingPolicyFor<P, 2> && ShiftingPolicyFor<P, 3>));

template <class P, int D>
concept WallPenetrationPolicyFor = requires(const P& p, ParticleCloud<D>& cloud,
                                            const TankBounds& tank, double l0) {
  { p.apply(cloud, tank, l0) } -> std::convertible_to<std::size_t>;
};

template <class P>
concept WallPenetrationPolicyType = NamedPolicy<P> && requires {
  { P::reflects } -> std::convertible_to<bool>;
} &&(!P::reflects || (WallPenetrationPolicyFor<P, 2> && WallPenetrationPolicyFor<P, 3>));

template <class P>
struct fits_constraint : std::bool_constant<ConstraintPolicyType<P>> {};
template <class P>
struct fits_collision : std::bool_constant<CollisionPolicyType<P>> {};
template <class P>
struct fits_ppe_density : std::bool_constant<PpeDensityPolicyType<P>> {};
template <class P>
struct fits_negative_pressure : std::bool_constant<NegativePressurePolicyType<P>> {};
template <class P>
struct fits_surface_pressure : std::bool_constant<SurfacePressurePolicyType<P>> {};
template <class P>
struct fits_escape : std::bool_constant<EscapePolicyType<P>> {};
template <class P>
struct fits_soil_pressure : std::bool_constant<SoilPressurePolicyType<P>> {};
template <class P>
struct fits_soil_boundary : std::bool_constant<SoilBoundaryPolicyType<P>> {};
template <class P>
struct fits_shifting : std::bool_constant<ShiftingPolicyType<P>> {};
template <class P>
struct fits_wall_penetration : std::bool_constant<WallPenetrationPolicyType<P>> {};

static_assert(every_alternative_fits<ConstraintPolicy, fits_constraint>);
static_assert(every_alternative_fits<CollisionPolicy, fits_collision>);
static_assert(every_alternative_fits<PpeDensityPolicy, fits_ppe_density>);
static_assert(every_alternative_fits<NegativePressurePolicy, fits_negative_pressure>);
static_assert(every_alternative_fits<SurfacePressurePolicy, fits_surface_pressure>);
static_assert(every_alternative_fits<EscapePolicy, fits_escape>);
static_assert(every_alternative_fits<SoilPressurePolicy, fits_soil_pressure>);
static_assert(every_alternative_fits<SoilBoundaryPolicy, fits_soil_boundary>);
static_assert(every_alternative_fits<ShiftingPolicy, fits_shifting>);
static_assert(every_alternative_fits<WallPenetrationPolicy, fits_wall_penetration>);

} // namespace mpslab
