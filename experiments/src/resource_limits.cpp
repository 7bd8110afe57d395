#include "experiments/src/resource_limits.hpp"

#include "experiments/src/run_folder.hpp"
#include "experiments/src/scenario.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

namespace mpslab {

double estimated_particles(const RunConfig& c) {
  if (!c.particles.file.empty())
    return 0.0;
  const auto& g = c.geometry;
  const double l0 = c.particles.l0;
  const double layers = wall_layer_count(g, c.policies.re_lap) + 1.0;
  const double fluid = (g.column_width / l0 + 1) * (g.column_height / l0 + 1);
  const double walls = layers * (g.tank_width / l0 + 2 * g.tank_height / l0 + 4 * layers);
  return fluid + walls;
}

std::uint64_t available_memory_bytes() {
  std::uint64_t available = 0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") {
      available = kib * 1024;
      break;
    }
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cgroup >> limit && limit != "max") {
    std::uint64_t bytes = 0;
    const auto [end, error] = std::from_chars(limit.data(), limit.data() + limit.size(), bytes);
    if (error == std::errc{} && end == limit.data() + limit.size() && bytes > 0)
      available = available == 0 ? bytes : std::min(available, bytes);
  }
  return available;
}

void check_run_memory(double particles, std::uint64_t limit, const std::string& source) {
  const bool given = limit > 0;
  if (!given)
    limit = available_memory_bytes();
  if (limit == 0 || particles <= 0)
    return;
  const double need = particles * run_bytes_per_particle;
  if (need <= static_cast<double>(limit))
    return;
  throw InputError(fmt::format(
      "{}: the run needs about {:.3g} GB ({:.3g} particles at about {:.0f} bytes each), more "
      "than the {:.3g} GB {}: expected a coarser particles.l0 or a smaller tank{}",
      source, need / 1e9, particles, run_bytes_per_particle, static_cast<double>(limit) / 1e9,
      given ? "of --max-memory" : "available on this machine",
      given ? "" : " (or --max-memory to set the limit)"));
}

std::uint64_t parse_byte_count(const std::string& text, const std::string& option) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(begin, end, value);
  double scale = 1.0;
  const std::string suffix(stop, end);
  if (suffix == "K" || suffix == "k")
    scale = 1024.0;
  else if (suffix == "M" || suffix == "m")
    scale = 1024.0 * 1024;
  else if (suffix == "G" || suffix == "g")
    scale = 1024.0 * 1024 * 1024;
  else if (suffix == "T" || suffix == "t")
    scale = 1024.0 * 1024 * 1024 * 1024;
  else if (!suffix.empty())
    scale = -1.0;
  if (text.empty() || error != std::errc{} || scale < 0 || !(value > 0) ||
      !std::isfinite(value * scale) || value * scale > 1e18)
    throw ConfigError(fmt::format("{} {}: expected a byte count > 0 with an optional K, M, G or T "
                                  "suffix, e.g. 8G",
                                  option, text));
  return static_cast<std::uint64_t>(value * scale);
}

} // namespace mpslab
