// Run-time side of the operator policies: setting keys by name, the list for `mpslab list`, matrix
// symmetry.
#include "operators/policies.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpslab {
namespace {

double parse_positive(std::string_view key, std::string_view value) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (error != std::errc{} || end != value.data() + value.size() || !std::isfinite(x) || !(x > 0.0))
    throw std::invalid_argument("policies." + std::string(key) +
                                ": expected a positive number, got '" + std::string(value) + "'");
  return x;
}

template <class Surface>
Surface& chosen_surface(OperatorPolicies& policies, std::string_view key) {
  if (auto* surface = std::get_if<Surface>(&policies.free_surface))
    return *surface;
  throw std::invalid_argument(
      "policies." + std::string(key) + " applies to free_surface = " + std::string(Surface::name) +
      ", but free_surface is " + std::string(policy_name(policies.free_surface)));
}

} // namespace

void set_operator_policy(OperatorPolicies& policies, std::string_view key, std::string_view value) {
  if (key == "radius")
    policies.radius = policy_from_name_or_throw<RadiusPolicy>("radius", value);
  else if (key == "weight")
    policies.weight = policy_from_name_or_throw<WeightPolicy>("weight", value);
  else if (key == "gradient")
    policies.gradient = policy_from_name_or_throw<GradientPolicy>("gradient", value);
  else if (key == "divergence")
    policies.divergence = policy_from_name_or_throw<DivergencePolicy>("divergence", value);
  else if (key == "laplacian")
    policies.laplacian = policy_from_name_or_throw<LaplacianPolicy>("laplacian", value);
  else if (key == "free_surface")
    policies.free_surface = policy_from_name_or_throw<FreeSurfacePolicy>("free_surface", value);
  else if (key == "re_n")
    policies.neighbours.re_n = parse_positive(key, value);
  else if (key == "re_lap")
    policies.neighbours.re_lap = parse_positive(key, value);
  else if (key == "beta")
    chosen_surface<NumberDensitySurface>(policies, key).beta = parse_positive(key, value);
  else if (key == "area_c") {
    const double c = parse_positive(key, value);
    if (auto* area = std::get_if<AreaSurface>(&policies.free_surface))
      area->c = c;
    else if (auto* covered = std::get_if<AreaCoveredSurface>(&policies.free_surface))
      covered->c = c;
    else
      chosen_surface<AreaScaledSurface>(policies, key).c = c;
  } else if (key == "count_ratio")
    chosen_surface<NeighbourCountSurface>(policies, key).ratio = parse_positive(key, value);
  else if (key == "alpha_radius")
    chosen_surface<AlphaShapeSurface>(policies, key).alpha_radius = parse_positive(key, value);
  else
    throw std::invalid_argument(
        "unknown policies key '" + std::string(key) +
        "'; valid: radius, weight, gradient, divergence, laplacian, free_surface, re_n, "
        "re_lap, beta, area_c, count_ratio, alpha_radius");
}

std::vector<OperatorPolicyAxis> operator_policy_axes() {
  return {{"radius", policy_list<RadiusPolicy>()},
          {"weight", policy_list<WeightPolicy>()},
          {"gradient", policy_list<GradientPolicy>()},
          {"divergence", policy_list<DivergencePolicy>()},
          {"laplacian", policy_list<LaplacianPolicy>()},
          {"free_surface", policy_list<FreeSurfacePolicy>()}};
}

bool ppe_matrix_symmetric(const RadiusPolicy& radius, const WeightPolicy& weight,
                          const LaplacianPolicy& laplacian) {
  return std::visit(
      [](const auto& r, const auto& w, const auto& l) {
        using R = std::remove_cvref_t<decltype(r)>;
        using W = std::remove_cvref_t<decltype(w)>;
        using L = std::remove_cvref_t<decltype(l)>;
        return R::keeps_ppe_symmetric && W::keeps_ppe_symmetric && L::keeps_ppe_symmetric;
      },
      radius, weight, laplacian);
}

} // namespace mpslab
