// The config file: reading one safely (load_config: missing, a directory, a device that never
// ends, empty), and writing resolved.toml, the effective configuration of a run, every key of
// config_fields.hpp with its value (defaults included), so that `mpslab run resolved.toml` repeats
// the run.
#include "experiments/src/config.hpp"

#include "experiments/src/config_fields.hpp"

#include <toml++/toml.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>

namespace mpslab {

// A config is a few kilobytes, a resolved.toml with every probe and snapshot time allowed well
// under a megabyte: anything past 16 MiB is not a config.
constexpr std::size_t max_config_bytes = 16 << 20;

RunConfig load_config(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw ConfigError(fmt::format("{}: no such config file", path));
  if (fs::is_directory(path, ec))
    throw ConfigError(fmt::format("{}: expected a config file, got a directory", path));
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(fmt::format("{}: cannot read the config file ({})", path,
                                  errno ? std::strerror(errno) : "the stream reported an error"));
  // Read at most max_config_bytes: a device such as /dev/zero, or a pipe, never ends.
  std::string text(max_config_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad())
    throw ConfigError(fmt::format("{}: cannot read the config file (read error)", path));
  if (text.size() > max_config_bytes)
    throw ConfigError(fmt::format("{}: expected a config file of at most {} bytes, got more (a "
                                  "device or another kind of file?)",
                                  path, max_config_bytes));
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ConfigError(fmt::format("{}: the config file is empty", path));
  return parse_config(text, path, overrides);
}

namespace {

struct FieldWriter {
  toml::table& table;
  void operator()(const char* name, double v, const Check&) { table.insert_or_assign(name, v); }
  void operator()(const char* name, int v, const Check&) {
    table.insert_or_assign(name, static_cast<int64_t>(v));
  }
  void operator()(const char* name, bool v, const Check&) { table.insert_or_assign(name, v); }
  void operator()(const char* name, const std::string& v, const Check&) {
    table.insert_or_assign(name, v);
  }
  template <class T>
  void operator()(const char* name, const std::vector<T>& v, const Check&) {
    toml::array array;
    for (const auto& x : v) {
      if constexpr (std::is_same_v<T, int>)
        array.push_back(static_cast<int64_t>(x));
      else
        array.push_back(x);
    }
    table.insert_or_assign(name, array);
  }
};

} // namespace

std::string to_toml(const RunConfig& config_in) {
  RunConfig config = config_in;
  toml::table root;
  root.insert("gravity", config.gravity);
  visit_sections(config, [&](const char* name, auto& section) {
    toml::table t;
    visit_fields(section, FieldWriter{t});
    root.insert(name, t);
  });
  if (!config.probes.empty()) {
    toml::array probes;
    for (auto& p : config.probes) {
      toml::table t;
      visit_fields(p, FieldWriter{t});
      probes.push_back(t);
    }
    root.insert("probes", probes);
  }
  std::ostringstream out;
  out << "# Effective configuration of this run (defaults included); rerun with: mpslab run "
         "resolved.toml\n";
  out << root << "\n";
  return out.str();
}

} // namespace mpslab
