#include "experiments/src/reference_curve.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace mpslab {
namespace {

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

bool finite_number(const std::string& text, double& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

} // namespace

ReferenceCurve read_reference_curve(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ReferenceFileError(fmt::format("{}: expected a CSV file, got a directory", path));
  std::ifstream in(path);
  if (!in)
    throw ReferenceFileError(fmt::format("{}: cannot open the file", path));
  ReferenceCurve curve;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
      line.erase(0, 3);
    line = trimmed(line);
    if (line.empty() || line[0] == '#')
      continue;
    const auto comma = line.find(',');
    const std::string first = trimmed(line.substr(0, comma));
    const std::string second = comma == std::string::npos ? "" : trimmed(line.substr(comma + 1));
    double x = 0.0, y = 0.0;
    if (!header) {
      if (comma == std::string::npos || second.find(',') != std::string::npos || first.empty() ||
          second.empty() || finite_number(first, x))
        throw ReferenceFileError(
            fmt::format("{}:{}: expected a header of two column names such as 'T,Z', got '{}'",
                        path, number, line));
      header = true;
      continue;
    }
    if (comma == std::string::npos || second.find(',') != std::string::npos ||
        !finite_number(first, x) || !finite_number(second, y))
      throw ReferenceFileError(
          fmt::format("{}:{}: expected two finite numbers 'x,y', got '{}'", path, number, line));
    if (!curve.x.empty() && !(x > curve.x.back()))
      throw ReferenceFileError(fmt::format("{}:{}: expected x increasing, got {} after {}", path,
                                           number, x, curve.x.back()));
    curve.x.push_back(x);
    curve.y.push_back(y);
  }
  if (in.bad())
    throw ReferenceFileError(fmt::format("{}: read error", path));
  if (!header)
    throw ReferenceFileError(fmt::format("{}: expected a header and data rows, got none", path));
  if (curve.x.size() < 2)
    throw ReferenceFileError(
        fmt::format("{}: expected at least two data rows, got {}", path, curve.x.size()));
  return curve;
}

} // namespace mpslab
