// The particle cloud of `mpslab operators` (operators_command.hpp): the CSV reader and its checks.
#include "experiments/src/operators_input.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <string_view>

namespace mpslab {
namespace {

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

} // namespace

InputCloud read_operator_cloud(const std::string& path) {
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

} // namespace mpslab
