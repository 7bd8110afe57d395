// The operator policies of docs/method.md section 2, one std::variant per axis (the registry), and
// what the MPS step needs to use them. Each alternative lives in its own header with its formula
// and reference.
//
//   axis          names                                   applied in
//   radius        uniform, averaged                       build_neighbour_list (with weight)
//   weight        none, length_ratio, volume_ratio        build_neighbour_list (with radius)
//   gradient      classic, directional, cmps, corrected   pressure_gradient (gradient.hpp)
//   divergence    classic, directional                    divergence (divergence.hpp)
//   laplacian     classic, instantaneous                  laplacian, laplacian_coefficients
//   free_surface  number_density, area, area_scaled,      detect_free_surface (free_surface.hpp)
//                 neighbour_count, alpha_shape
//
// Use: build the list once per step (one visit on radius x weight, which are applied together),
// then visit each phase's own variant once, e.g.
//   std::visit([&](const auto& g) { pressure_gradient(g, cloud, list, ref, p, grad); }, gradient);
// Never visit all axes at once (docs/architecture.md "Policies").
#pragma once

#include "operators/averaged_radius.hpp"
#include "operators/length_ratio_weight.hpp"
#include "operators/no_weight_scaling.hpp"
#include "operators/uniform_radius.hpp"
#include "operators/volume_ratio_weight.hpp"

#include "operators/classic_gradient.hpp"
#include "operators/cmps_gradient.hpp"
#include "operators/corrected_gradient.hpp"
#include "operators/corrected_minimum_gradient.hpp"
#include "operators/directional_gradient.hpp"
#include "operators/gradient.hpp"

#include "operators/classic_divergence.hpp"
#include "operators/directional_divergence.hpp"
#include "operators/divergence.hpp"

#include "operators/classic_laplacian.hpp"
#include "operators/instantaneous_laplacian.hpp"
#include "operators/inverse_square_laplacian.hpp"
#include "operators/laplacian.hpp"

#include "operators/alpha_shape_surface.hpp"
#include "operators/area_covered_surface.hpp"
#include "operators/area_scaled_surface.hpp"
#include "operators/area_surface.hpp"
#include "operators/free_surface.hpp"
#include "operators/neighbour_count_surface.hpp"
#include "operators/number_density_surface.hpp"

#include "operators/neighbour_list.hpp"
#include "operators/number_density.hpp"
#include "operators/policy_registry.hpp"
#include "operators/reference_values.hpp"

#include "operators/policy_parameter.hpp"

#include <concepts>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

namespace mpslab {

using RadiusPolicy = std::variant<UniformRadius, AveragedRadius>;
using WeightPolicy = std::variant<NoWeightScaling, LengthRatioWeight, VolumeRatioWeight>;
using GradientPolicy = std::variant<ClassicGradient, DirectionalGradient, CmpsGradient,
                                    CorrectedGradient, CorrectedMinimumGradient>;
using DivergencePolicy = std::variant<ClassicDivergence, DirectionalDivergence>;
using LaplacianPolicy =
    std::variant<ClassicLaplacian, InstantaneousLaplacian, InverseSquareLaplacian>;
using FreeSurfacePolicy =
    std::variant<NumberDensitySurface, AreaSurface, AreaScaledSurface, AreaCoveredSurface,
                 NeighbourCountSurface, AlphaShapeSurface>;

// The concept of each axis, checked here for every alternative of its variant (a new policy that
// misses a member fails to compile with its name in the message). Free-surface policies are
// per-particle (FreeSurfacePolicyFor) except alpha_shape, which has its own detect_free_surface
// overload.
template <class P>
concept RadiusPolicyType = requires(double x) {
  { P::name } -> std::convertible_to<std::string_view>;
  { P::description } -> std::convertible_to<std::string_view>;
  { P::radius(x, x, x, x) } -> std::convertible_to<double>;
};
template <class P>
concept WeightScalingPolicyType = requires(double x) {
  { P::name } -> std::convertible_to<std::string_view>;
  { P::description } -> std::convertible_to<std::string_view>;
  { P::template scale<2>(x, x) } -> std::convertible_to<double>;
  { P::template scale<3>(x, x) } -> std::convertible_to<double>;
};
template <class P>
struct fits_radius : std::bool_constant<RadiusPolicyType<P>> {};
template <class P>
struct fits_weight : std::bool_constant<WeightScalingPolicyType<P>> {};
template <class P>
struct fits_gradient : std::bool_constant<GradientPolicyFor<P, 2> && GradientPolicyFor<P, 3>> {};
template <class P>
struct fits_divergence
    : std::bool_constant<DivergencePolicyFor<P, 2> && DivergencePolicyFor<P, 3>> {};
template <class P>
struct fits_laplacian : std::bool_constant<LaplacianPolicyFor<P, 2> && LaplacianPolicyFor<P, 3>> {};
template <class P>
struct fits_free_surface
    : std::bool_constant<(FreeSurfacePolicyFor<P, 2> && FreeSurfacePolicyFor<P, 3>) ||
                         std::same_as<P, AlphaShapeSurface>> {};
template <class Variant, template <class> class Fits>
constexpr bool every_alternative_fits = false;
template <class... P, template <class> class Fits>
constexpr bool every_alternative_fits<std::variant<P...>, Fits> = (Fits<P>::value && ...);

// The same alternatives as type lists, for TEMPLATE_LIST_TEST_CASE and benchmarks.
template <class Variant>
struct policy_types;
template <class... P>
struct policy_types<std::variant<P...>> {
  using type = std::tuple<P...>;
};
template <class Variant>
using policy_types_t = typename policy_types<Variant>::type;

static_assert(every_alternative_fits<RadiusPolicy, fits_radius>);
static_assert(every_alternative_fits<WeightPolicy, fits_weight>);
static_assert(every_alternative_fits<GradientPolicy, fits_gradient>);
static_assert(every_alternative_fits<DivergencePolicy, fits_divergence>);
static_assert(every_alternative_fits<LaplacianPolicy, fits_laplacian>);
static_assert(every_alternative_fits<FreeSurfacePolicy, fits_free_surface>);

// One choice per axis; the defaults are classic MPS (Koshizuka & Oka 1996) with the textbook radii.
struct OperatorPolicies {
  RadiusPolicy radius = UniformRadius{};
  WeightPolicy weight = NoWeightScaling{};
  GradientPolicy gradient = ClassicGradient{};
  DivergencePolicy divergence = ClassicDivergence{};
  LaplacianPolicy laplacian = ClassicLaplacian{};
  FreeSurfacePolicy free_surface = NumberDensitySurface{};
  NeighbourParams neighbours; // re_n, re_lap, l0
};

// Sets one key of the [policies] table / `--policy key=value`:
//   radius, weight, gradient, divergence, laplacian, free_surface   a policy name of that axis
//   re_n, re_lap                                                     radii in diameters (> 0)
//   a parameter that the chosen free-surface policy declares (its parameters(): beta, area_c,
//   count_ratio, alpha_radius), within its declared range
// A parameter of a test that is not the chosen one is an error (it would be silently unused), so
// set free_surface first. Throws std::invalid_argument naming the key and the valid names or
// values.
void set_operator_policy(OperatorPolicies& policies, std::string_view key, std::string_view value);
// The free-surface policies that declare a parameter `key`, comma-separated ("" if none).
std::string free_surface_policies_with(std::string_view key);
// A finite number, or std::invalid_argument naming policies.<key>.
double parse_policy_number(std::string_view key, std::string_view value);

// Every axis with its alternatives, for `mpslab list`.
struct OperatorPolicyAxis {
  std::string_view axis;
  std::vector<PolicyInfo> policies;
};
std::vector<OperatorPolicyAxis> operator_policy_axes();

// Whether the pressure Poisson matrix of this policy set is symmetric (docs/method.md section 2),
// from each policy's keeps_ppe_symmetric: only the classic Laplacian with the uniform radius and
// no size weight gives w_ij = w_ji and one normalisation, i.e. a symmetric matrix (provided the
// assembly keeps the row coefficient c_i out of the matrix, or all c_i are equal: soil particles
// with their own reference values have their own c_i, so divide row i by c_i). Anything else:
// general.
bool ppe_matrix_symmetric(const RadiusPolicy& radius, const WeightPolicy& weight,
                          const LaplacianPolicy& laplacian);

// The neighbour list and the reference values with the run-time radius and weight policies (one
// visit on the two axes that are applied together; 6 instantiations, compiled once in
// neighbour_list.cpp / reference_values.cpp).
template <int D>
void build_neighbour_list(const RadiusPolicy& radius, const WeightPolicy& weight,
                          const ParticleCloud<D>& cloud, const NeighbourParams& params,
                          NeighbourList<D>& list) {
  std::visit(
      [&](const auto& r, const auto& s) {
        build_neighbour_list<std::remove_cvref_t<decltype(r)>, std::remove_cvref_t<decltype(s)>>(
            cloud, params, list);
      },
      radius, weight);
}

template <int D>
ReferenceValues reference_values(const RadiusPolicy& radius, const WeightPolicy& weight,
                                 const ParticleCloud<D>& cloud, const NeighbourParams& params) {
  return std::visit(
      [&](const auto& r, const auto& s) {
        return reference_values<std::remove_cvref_t<decltype(r)>, std::remove_cvref_t<decltype(s)>>(
            cloud, params);
      },
      radius, weight);
}

template <int D>
ReferenceValue lattice_reference_value(const RadiusPolicy& radius, const WeightPolicy& weight,
                                       const NeighbourParams& params, double L) {
  return std::visit(
      [&](const auto& r, const auto& s) {
        return lattice_reference_value<std::remove_cvref_t<decltype(r)>,
                                       std::remove_cvref_t<decltype(s)>, D>(params, L);
      },
      radius, weight);
}

} // namespace mpslab
