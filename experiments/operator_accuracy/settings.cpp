// The command line of the operator-accuracy study:
//
//   operator_accuracy --out DIR [--dimension 2|3] [--resolutions 24,34,...] [--jitter 0.1,0.2,0.3]
//                     [--seed 12345] [--re-n 2.1] [--re-lap 3.1] [--grain-ratio 5]
#include "operator_accuracy.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mpslab::operator_accuracy {
namespace {

std::vector<int> parse_ints(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    values.push_back(std::stoi(item));
  return values;
}

std::vector<double> parse_doubles(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    values.push_back(std::stod(item));
  return values;
}

} // namespace

std::vector<int> default_resolutions(int dimension) {
  if (dimension == 3)
    return {20, 24, 28, 34, 40, 48, 57, 66};
  return {24, 34, 48, 68, 96, 136, 192, 272};
}

Settings parse_settings(int argc, char** argv) {
  Settings s;
  for (int k = 0; k < argc; ++k)
    s.command.emplace_back(argv[k]);
  for (int k = 1; k < argc; ++k) {
    const std::string key = argv[k];
    if (k + 1 >= argc)
      throw std::invalid_argument(key + ": missing value");
    const std::string value = argv[++k];
    if (key == "--out")
      s.out = value;
    else if (key == "--dimension")
      s.dimension = std::stoi(value);
    else if (key == "--resolutions")
      s.resolutions = parse_ints(value);
    else if (key == "--jitter")
      s.jitter = parse_doubles(value);
    else if (key == "--seed")
      s.seed = std::stoul(value);
    else if (key == "--re-n")
      s.re_n = std::stod(value);
    else if (key == "--re-lap")
      s.re_lap = std::stod(value);
    else if (key == "--grain-ratio")
      s.grain_ratio = std::stod(value);
    else
      throw std::invalid_argument("unknown option " + key);
  }
  if (s.out.empty())
    throw std::invalid_argument("--out DIR is required");
  if (s.dimension != 2 && s.dimension != 3)
    throw std::invalid_argument("--dimension: expected 2 or 3, got " + std::to_string(s.dimension));
  if (s.resolutions.empty())
    s.resolutions = default_resolutions(s.dimension);
  if (s.resolutions.size() < 3)
    throw std::invalid_argument("need at least 3 resolutions to fit an order");
  for (const int n : s.resolutions)
    if (n < 4)
      throw std::invalid_argument("--resolutions: at least 4 particles a side, got " +
                                  std::to_string(n));
  if (!(s.grain_ratio >= 1.0) || std::abs(s.grain_ratio - std::round(s.grain_ratio)) > 1e-12)
    throw std::invalid_argument("--grain-ratio: expected a whole number >= 1");
  return s;
}

} // namespace mpslab::operator_accuracy
