// Run-time side of the operator policies: setting keys by name, the list for `mpslab list`, matrix
// symmetry.
#include "operators/policies.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpslab {

double parse_policy_number(std::string_view key, std::string_view value) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (error != std::errc{} || end != value.data() + value.size() || !std::isfinite(x))
    throw std::invalid_argument("policies." + std::string(key) + ": expected a number, got '" +
                                std::string(value) + "'");
  return x;
}

namespace {

double parse_positive(std::string_view key, std::string_view value) {
  const double x = parse_policy_number(key, value);
  if (!(x > 0.0))
    throw std::invalid_argument("policies." + std::string(key) +
                                ": expected a positive number, got '" + std::string(value) + "'");
  return x;
}

// The keys of every declared free-surface parameter, once each.
std::vector<std::string> free_surface_parameter_keys() {
  std::vector<std::string> keys;
  for_each_variant_parameter<FreeSurfacePolicy>([&](std::string_view, const auto& p) {
    if (std::find(keys.begin(), keys.end(), p.key) == keys.end())
      keys.emplace_back(p.key);
  });
  return keys;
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
  else if (!free_surface_policies_with(key).empty()) {
    if (!set_policy_parameter(policies.free_surface, key, parse_policy_number(key, value)))
      throw std::invalid_argument("policies." + std::string(key) + " applies to free_surface = " +
                                  free_surface_policies_with(key) + ", but free_surface is " +
                                  std::string(policy_name(policies.free_surface)));
  } else {
    std::string valid =
        "radius, weight, gradient, divergence, laplacian, free_surface, re_n, re_lap";
    for (const auto& k : free_surface_parameter_keys())
      valid += ", " + k;
    throw std::invalid_argument("unknown policies key '" + std::string(key) + "'; valid: " + valid);
  }
}

std::string free_surface_policies_with(std::string_view key) {
  std::string names;
  for_each_variant_parameter<FreeSurfacePolicy>([&](std::string_view policy, const auto& p) {
    if (p.key == key)
      names += (names.empty() ? "" : ", ") + std::string(policy);
  });
  return names;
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
