// A policy's numeric parameters, declared once in the policy itself:
//   static constexpr auto parameters() {
//     return std::array{PolicyParameter<NumberDensitySurface>{"beta", &NumberDensitySurface::beta,
//                                                              0.0, 1.0, true, "threshold of
//                                                              n/n0"}};
//   }
// gives each parameter its key (the [policies] key of a run config and the key of
// `mpslab operators --policy`), its member (whose initialiser is the default), its admissible
// range and one line of documentation. Config reading and validation, resolved.toml, `mpslab list`
// and `mpslab operators --policy` all read this declaration. Two policies of one axis may share a
// key (the three area tests share area_c): one value then sets both, and their declarations must
// agree (checked in tests/operators/test_policy_parameters.cpp).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace mpslab {

template <class Policy>
struct PolicyParameter {
  std::string_view key;
  double Policy::*member;
  double min;
  double max;
  bool min_exclusive; // min < x rather than min <= x
  std::string_view doc;

  bool admits(double x) const {
    return std::isfinite(x) && (min_exclusive ? x > min : x >= min) && x <= max;
  }
  double default_value() const { return Policy{}.*member; }
};

template <class P>
concept ParameterisedPolicy = requires {
  P::parameters();
};

// f(parameter) for each declared parameter of P (nothing for a policy without parameters).
template <class P, class F>
void for_each_parameter(F&& f) {
  if constexpr (ParameterisedPolicy<P>)
    for (const auto& parameter : P::parameters())
      f(parameter);
}

// f(P::name, parameter) for each declared parameter of each alternative P of a policy variant.
template <class Variant, class F>
void for_each_variant_parameter(F&& f) {
  [&]<std::size_t... k>(std::index_sequence<k...>) {
    (for_each_parameter<std::variant_alternative_t<k, Variant>>(
         [&](const auto& p) { f(std::variant_alternative_t<k, Variant>::name, p); }),
     ...);
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
}

// A parameter value as the messages and `mpslab list` print it ("%g").
inline std::string parameter_value_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

// "> 0 and <= 1", the range of a parameter in words.
template <class P>
std::string admissible_range(const PolicyParameter<P>& p) {
  return std::string(p.min_exclusive ? "> " : ">= ") + parameter_value_text(p.min) +
         " and <= " + parameter_value_text(p.max);
}

// Sets the parameter `key` of the chosen alternative of a policy variant. Returns false when that
// alternative declares no parameter of this name; throws std::invalid_argument naming the key and
// its range when the value is outside it.
template <class Variant>
bool set_policy_parameter(Variant& policy, std::string_view key, double value) {
  return std::visit(
      [&](auto& chosen) {
        using P = std::remove_cvref_t<decltype(chosen)>;
        bool found = false;
        for_each_parameter<P>([&](const PolicyParameter<P>& p) {
          if (p.key != key)
            return;
          if (!p.admits(value))
            throw std::invalid_argument("policies." + std::string(key) + ": expected a number " +
                                        admissible_range(p) + ", got " +
                                        parameter_value_text(value));
          chosen.*p.member = value;
          found = true;
        });
        return found;
      },
      policy);
}

} // namespace mpslab
