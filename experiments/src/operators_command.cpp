// `mpslab operators`: read a cloud, apply the chosen operator policies, write the per-particle
// values.
#include "experiments/src/operators_command.hpp"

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

class CommandError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A write that failed (a full disk, a closed pipe): a fault, exit code 3.
class WriteError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Positions and sizes beyond this (m) are refused: the neighbour grid spans the cloud's extent.
constexpr double max_coordinate = 1e4;

struct InputCloud {
  ParticleCloud<2> cloud;
  std::vector<std::size_t> line; // file line of each particle
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const auto comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos)
      break;
    line.remove_prefix(comma + 1);
  }
  return fields;
}

double parse_number(std::string_view text, const std::string& where, std::string_view column) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size())
    throw CommandError(where + ": column '" + std::string(column) + "': not a number: '" +
                       std::string(text) + "'");
  if (!std::isfinite(x))
    throw CommandError(where + ": column '" + std::string(column) + "': not finite: '" +
                       std::string(text) + "'");
  return x;
}

InputCloud read_cloud(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw CommandError(path + ": expected a cloud file, got " +
                       (std::filesystem::is_directory(path, ec) ? "a directory"
                        : std::filesystem::exists(path, ec)     ? "a device, a pipe or a socket"
                                                                : "no such file"));
  std::ifstream file(path);
  if (!file)
    throw CommandError(path + ": cannot open (" + std::strerror(errno) + ")");
  InputCloud input;
  std::map<std::string, std::size_t, std::less<>> column;
  std::string text;
  std::size_t line_number = 0;
  const std::vector<std::string> required{"x", "y", "diameter", "kind", "u", "v", "p"};
  while (std::getline(file, text)) {
    ++line_number;
    const std::string_view line = trim(text);
    if (line.empty() || line.front() == '#')
      continue;
    const auto fields = split(line);
    const std::string where = path + ":" + std::to_string(line_number);
    if (column.empty()) {
      for (std::size_t k = 0; k < fields.size(); ++k)
        if (!column.emplace(std::string(fields[k]), k).second)
          throw CommandError(where + ": column '" + std::string(fields[k]) + "' given twice");
      for (const auto& name : required)
        if (!column.contains(name))
          throw CommandError(where + ": missing column '" + name +
                             "' (need x, y, diameter, kind, u, v, p)");
      continue;
    }
    if (fields.size() != column.size())
      throw CommandError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                         std::to_string(column.size()));
    auto number = [&](std::string_view name) {
      return parse_number(fields[column.find(name)->second], where, name);
    };
    const std::string_view kind_name = fields[column.at("kind")];
    const auto kind = parse_particle_kind(kind_name);
    if (!kind)
      throw CommandError(where + ": unknown kind '" + std::string(kind_name) +
                         "' (valid: fluid, soil, wall, dummy)");
    const double diameter = number("diameter");
    if (!(diameter > 0.0) || diameter > max_coordinate)
      throw CommandError(where + ": column 'diameter': expected 0 < diameter <= 1e4 m, got " +
                         std::string(fields[column.at("diameter")]));
    for (const char* axis : {"x", "y"})
      if (std::abs(number(axis)) > max_coordinate)
        throw CommandError(where + ": column '" + axis + "': expected |value| <= 1e4 m, got " +
                           std::string(fields[column.at(axis)]));
    int group = -1;
    if (column.contains("group")) {
      const double g = number("group");
      if (g != std::floor(g) || g < -1 || g > std::numeric_limits<int>::max())
        throw CommandError(where + ": group must be an integer >= -1");
      group = static_cast<int>(g);
    }
    const std::size_t i = input.cloud.add(*kind, diameter, 1000.0, Vec<2>(number("x"), number("y")),
                                          Vec<2>(number("u"), number("v")), group);
    input.cloud.pressure[i] = number("p");
    input.line.push_back(line_number);
  }
  if (column.empty())
    throw CommandError(path + ": empty file (no header)");
  if (input.cloud.empty())
    throw CommandError(path + ": no particles");
  std::vector<std::size_t> order(input.cloud.size());
  std::iota(order.begin(), order.end(), 0);
  const auto& x = input.cloud.position;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(x[a].x(), x[a].y()) < std::pair(x[b].x(), x[b].y());
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (x[order[k]] == x[order[k - 1]]) {
      const auto [first, second] = std::minmax(input.line[order[k]], input.line[order[k - 1]]);
      throw CommandError(path + ":" + std::to_string(second) + ": same point as line " +
                         std::to_string(first));
    }
  return input;
}

struct SurfaceColumn {
  std::string name;
  FreeSurfacePolicy test;
};

} // namespace

int run_operators_command(const OperatorsCommandArguments& arguments, std::ostream& out,
                          std::ostream& err) {
  try {
    const InputCloud input = read_cloud(arguments.cloud_path);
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
