// `mpslab operators`: read a cloud, apply the chosen operator policies, write the per-particle
// values.
#include "experiments/src/operators_command.hpp"
#include "experiments/src/operators_input.hpp"

#include "operators/policies.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace mpslab {
namespace {

// A write that failed (a full disk, a closed pipe): a fault, exit code 3.
class WriteError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct SurfaceColumn {
  std::string name;
  FreeSurfacePolicy test;
};

} // namespace

int run_operators_command(const OperatorsCommandArguments& arguments, std::ostream& out,
                          std::ostream& err) {
  try {
    const InputCloud input = read_operator_cloud(arguments.cloud_path);
    const ParticleCloud<2>& cloud = input.cloud;
    const std::size_t N = cloud.size();

    OperatorPolicies policies;
    std::vector<FreeSurfacePolicy> tests;
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      (tests.emplace_back(std::in_place_index<k>), ...);
    }
    (std::make_index_sequence<std::variant_size_v<FreeSurfacePolicy>>{});
    std::optional<std::size_t> only_test;
    for (const auto& setting : arguments.policies) {
      const auto equals = setting.find('=');
      if (equals == std::string::npos)
        throw CommandError("--policy '" + setting + "': expected key=value");
      const std::string key = setting.substr(0, equals), value = setting.substr(equals + 1);
      if (key == "free_surface") {
        only_test = policy_from_name_or_throw<FreeSurfacePolicy>("free_surface", value).index();
      } else if (!free_surface_policies_with(key).empty()) {
        // A threshold key acts on every test in `tests` that declares it.
        const double x = parse_policy_number(key, value);
        for (auto& test : tests)
          set_policy_parameter(test, key, x);
      } else {
        set_operator_policy(policies, key, value);
      }
    }

    double l0 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < N; ++i)
      if (cloud.kind[i] == ParticleKind::fluid)
        l0 = std::min(l0, cloud.diameter[i]);
    if (arguments.l0) {
      l0 = *arguments.l0;
      if (!(l0 > 0.0) || l0 > max_coordinate)
        throw CommandError("--l0 " + fmt::format("{}", l0) + ": expected 0 < l0 <= 1e4 m");
    }
    if (!(l0 > 0.0) || !std::isfinite(l0))
      throw CommandError(arguments.cloud_path + ": no fluid particle to take l0 from (give l0)");
    policies.neighbours.l0 = l0;

    NeighbourList<2> list;
    build_neighbour_list(policies.radius, policies.weight, cloud, policies.neighbours, list);
    const ReferenceValues ref =
        reference_values(policies.radius, policies.weight, cloud, policies.neighbours);

    std::vector<double> n(N), div(N), lap(N);
    std::vector<Vec<2>> n_k(N), grad(N);
    number_density(list, n);
    directional_number_density(list, n_k);
    std::visit([&](const auto& d) { divergence(d, cloud, list, ref, cloud.velocity, div); },
               policies.divergence);
    std::visit([&](const auto& g) { pressure_gradient(g, cloud, list, ref, cloud.pressure, grad); },
               policies.gradient);
    std::visit([&](const auto& l) { laplacian(l, cloud, list, ref, cloud.pressure, lap); },
               policies.laplacian);

    std::vector<std::string> surface_names;
    std::vector<std::vector<char>> surface;
    for (std::size_t t = 0; t < tests.size(); ++t) {
      if (only_test && *only_test != t)
        continue;
      surface_names.push_back("surface_" + std::string(policy_name(tests[t])));
      surface.emplace_back(N);
      std::visit(
          [&](const auto& test) { detect_free_surface(test, cloud, list, ref, n, surface.back()); },
          tests[t]);
    }

    std::ofstream file;
    if (!arguments.out_path.empty()) {
      file.open(arguments.out_path);
      if (!file)
        throw CommandError(arguments.out_path + ": cannot write");
    }
    std::ostream& csv = arguments.out_path.empty() ? out : file;
    csv.precision(17);
    csv << "n,n_x,n_y,div_u,grad_p_x,grad_p_y,lap_p";
    for (const auto& name : surface_names)
      csv << ',' << name;
    csv << '\n';
    for (std::size_t i = 0; i < N; ++i) {
      csv << n[i] << ',' << n_k[i].x() << ',' << n_k[i].y() << ',' << div[i] << ',' << grad[i].x()
          << ',' << grad[i].y() << ',' << lap[i];
      for (const auto& flags : surface)
        csv << ',' << int(flags[i]);
      csv << '\n';
    }
    csv.flush();
    if (file.is_open())
      file.close();
    if (!csv || (!arguments.out_path.empty() && !file))
      throw WriteError((arguments.out_path.empty() ? "standard output" : arguments.out_path) +
                       ": write failed");
    return 0;
  } catch (const WriteError& e) {
    err << "mpslab operators: " << e.what() << '\n';
    return 3;
  } catch (const CommandError& e) {
    err << "mpslab operators: " << e.what() << '\n';
  } catch (const std::invalid_argument& e) {
    err << "mpslab operators: " << e.what() << '\n';
  } catch (const std::length_error& e) {
    err << "mpslab operators: " << arguments.cloud_path << ": the cloud is too large (" << e.what()
        << ")\n";
  } catch (const std::bad_alloc&) {
    err << "mpslab operators: " << arguments.cloud_path << ": not enough memory for this cloud\n";
  }
  return 2;
}

} // namespace mpslab
