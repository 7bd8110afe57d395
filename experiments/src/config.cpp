// Parsing and validation of run configs with toml++ (the file itself, and resolved.toml:
// config_file.cpp): errors name the file, line, key and what was expected.
#include "experiments/src/config.hpp"

#include "experiments/src/config_fields.hpp"
#include "experiments/src/config_validation.hpp"
#include "experiments/src/reference_curve.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

namespace mpslab {
namespace {

// Where each key came from, for error messages: "file:line" or "--set key".
struct Origins {
  std::string file;
  std::set<std::string> overridden;
  std::map<std::string, int> lines;

  std::string where(const std::string& key) const {
    if (overridden.count(key))
      return fmt::format("--set {}", key);
    // A section that only a --set made (e.g. a misspelt one) is blamed on that --set.
    if (!lines.count(key))
      for (const auto& o : overridden)
        if (o.rfind(key + ".", 0) == 0)
          return fmt::format("--set {}", o);
    auto it = lines.find(key);
    return it == lines.end() ? file : fmt::format("{}:{}", file, it->second);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw ConfigError(fmt::format("{}: key '{}': {}", where(key), key, message));
  }
};

std::string describe(const Check& c) {
  if (!c.choices.empty())
    return "one of: " + fmt::format("{}", fmt::join(c.choices, ", "));
  std::string lo =
      std::isinf(c.min) ? "" : fmt::format("{} {}", c.min_exclusive ? ">" : ">=", c.min);
  std::string hi = std::isinf(c.max) ? "" : fmt::format("<= {}", c.max);
  if (lo.empty() && hi.empty())
    return "any value";
  return lo.empty() ? hi : hi.empty() ? lo : lo + " and " + hi;
}

void check_number(const Origins& o, const std::string& key, double x, const Check& c) {
  const bool ok = std::isfinite(x) && (c.min_exclusive ? x > c.min : x >= c.min) && x <= c.max;
  if (!ok)
    o.fail(key, fmt::format("expected a finite number {}, got {}", describe(c), x));
}

// Reads one TOML node into a typed member.
struct FieldReader {
  const Origins& origins;
  std::string key;
  const toml::node& node;

  void read(double& out, const Check& c) const {
    auto v = node.value<double>();
    if (!v || node.is_boolean())
      origins.fail(key, "expected a number");
    check_number(origins, key, *v, c);
    out = *v;
  }
  void read(int& out, const Check& c) const {
    if (!node.is_integer())
      origins.fail(key, "expected an integer");
    const auto v = node.as_integer()->get();
    check_number(origins, key, static_cast<double>(v), c);
    out = static_cast<int>(v);
  }
  void read(bool& out, const Check&) const {
    if (!node.is_boolean())
      origins.fail(key, "expected true or false");
    out = node.as_boolean()->get();
  }
  void read(std::string& out, const Check& c) const {
    if (!node.is_string())
      origins.fail(key, "expected a string");
    out = node.as_string()->get();
    if (!c.choices.empty() && std::find(c.choices.begin(), c.choices.end(), out) == c.choices.end())
      origins.fail(key, fmt::format("unknown name '{}', expected {}", out, describe(c)));
  }
  template <class T>
  void read(std::vector<T>& out, const Check& c) const {
    const toml::array* array = node.as_array();
    if (!array)
      origins.fail(key, "expected an array");
    std::vector<T> values;
    for (const toml::node& element : *array) {
      T value{};
      FieldReader{origins, key, element}.read(value, c);
      values.push_back(value);
    }
    out = std::move(values);
  }
};

template <class Section>
void read_section(const toml::table& table, const std::string& section, Section& out,
                  const Origins& origins) {
  std::set<std::string> known;
  visit_fields(out, [&](const char* name, auto&, const Check&) { known.insert(name); });
  for (auto&& [k, node] : table) {
    const std::string key = section + "." + std::string(k.str());
    if (!known.count(std::string(k.str())))
      origins.fail(key, fmt::format("unknown key, expected one of: {}", fmt::join(known, ", ")));
  }
  visit_fields(out, [&](const char* name, auto& member, const Check& check) {
    if (const toml::node* node = table.get(name))
      FieldReader{origins, section + "." + name, *node}.read(member, check);
  });
}

std::map<std::string, int> source_lines(const toml::table& root) {
  std::map<std::string, int> lines;
  for (auto&& [section, node] : root) {
    lines[std::string(section.str())] = static_cast<int>(node.source().begin.line);
    if (const toml::table* t = node.as_table())
      for (auto&& [k, v] : *t)
        lines[std::string(section.str()) + "." + std::string(k.str())] =
            static_cast<int>(v.source().begin.line);
  }
  return lines;
}

void apply_override(toml::table& root, const std::string& assignment, Origins& origins) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  const bool top_level = eq != std::string::npos && assignment.substr(0, eq) == "gravity";
  if (eq == std::string::npos || (!top_level && (dot == std::string::npos || dot > eq)))
    throw ConfigError(
        fmt::format("--set {}: expected section.key=value (or gravity=value)", assignment));
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}}; // a bare word is a string
  }
  if (parsed.size() != 1) // "1\n[geometry]\n..." would set more than the key named
    throw ConfigError(fmt::format("--set {}: expected one value after '=', got more TOML (a line "
                                  "break in the value?)",
                                  assignment.substr(0, eq)));
  if (top_level) {
    root.insert_or_assign("gravity", *parsed.get("v"));
    origins.overridden.insert("gravity");
    return;
  }
  const std::string section = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  if (!root.contains(section))
    root.insert(section, toml::table{});
  toml::table* table = root[section].as_table();
  if (!table)
    throw ConfigError(fmt::format("--set {}: '{}' is not a table", assignment, section));
  table->insert_or_assign(key, *parsed.get("v"));
  origins.overridden.insert(section + "." + key);
}

} // namespace

RunConfig parse_config(const std::string& text, const std::string& source_name,
                       const std::vector<std::string>& overrides) {
  Origins origins{source_name, {}, {}};
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(fmt::format("{}:{}: TOML syntax error: {}", source_name,
                                  e.source().begin.line, e.description()));
  }
  origins.lines = source_lines(root);
  for (const auto& o : overrides)
    apply_override(root, o, origins);

  RunConfig config;
  config.source_path = source_name;
  config.name = std::filesystem::path(source_name).stem().string();
  std::set<std::string> sections{"probes", "gravity"};
  visit_sections(config, [&](const char* name, auto&) { sections.insert(name); });
  for (auto&& [k, node] : root) {
    const std::string name(k.str());
    if (!sections.count(name))
      origins.fail(name,
                   fmt::format("unknown section, expected one of: {}", fmt::join(sections, ", ")));
    if (name != "probes" && name != "gravity" && !node.is_table())
      origins.fail(name, "expected a table [" + name + "]");
  }
  visit_sections(config, [&](const char* name, auto& section) {
    if (const toml::table* t = root[name].as_table())
      read_section(*t, name, section, origins);
  });
  if (const toml::node* g = root.get("gravity"))
    FieldReader{origins, "gravity", *g}.read(config.gravity, any());
  if (const toml::node* probes = root.get("probes")) {
    const toml::array* array = probes->as_array();
    if (!array || !array->is_array_of_tables())
      origins.fail("probes", "expected [[probes]] tables");
    for (const toml::node& p : *array) {
      ProbeConfig probe;
      Origins local = origins;
      local.lines["probes"] = static_cast<int>(p.source().begin.line);
      read_section(*p.as_table(), "probes", probe, local);
      if (probe.name.empty())
        local.fail("probes", "every probe needs a name");
      config.probes.push_back(probe);
    }
  }
  for (const char* required :
       {"geometry.tank_width", "geometry.tank_height", "particles.l0", "time.end"})
    if (!origins.lines.count(required) && !origins.overridden.count(required))
      throw ConfigError(fmt::format("{}: missing required key '{}'", source_name, required));

  // Paths relative to the config file become absolute, so resolved.toml works from its run folder.
  for (std::string* path :
       {&config.particles.file, &config.output.front_reference, &config.output.residual_reference})
    if (!path->empty() && std::filesystem::path(*path).is_relative())
      *path = std::filesystem::absolute(std::filesystem::path(source_name).parent_path() / *path)
                  .lexically_normal()
                  .string();
  // Input files must exist before anything runs (a missing front reference would be silently
  // skipped).
  const std::pair<const char*, const std::string*> inputs[] = {
      {"particles.file", &config.particles.file},
      {"output.front_reference", &config.output.front_reference},
      {"output.residual_reference", &config.output.residual_reference}};
  for (const auto& [key, path] : inputs) {
    std::error_code ec;
    if (path->empty() || std::filesystem::is_regular_file(*path, ec))
      continue;
    const char* what = std::filesystem::is_directory(*path, ec) ? "a directory"
                       : std::filesystem::exists(*path, ec)
                           ? "not a regular file: a device, a pipe or a socket"
                           : "no such file";
    origins.fail(key, fmt::format("expected an existing file, got '{}' ({})", *path, what));
  }
  for (const auto& [key, path] : {inputs[1], inputs[2]})
    if (!path->empty())
      try {
        read_reference_curve(*path);
      } catch (const ReferenceFileError& e) {
        origins.fail(key, fmt::format("expected a reference curve: {}", e.what()));
      }
  const ConfigFailure fail = [&](const std::string& key, const std::string& message) {
    origins.fail(key, message);
  };
  resolve_solver_choice(
      config.solver,
      [&](const std::string& key) {
        return origins.overridden.count(key) ? 2 : origins.lines.count(key) ? 1 : 0;
      },
      fail);
  validate_config(config, fail);
  return config;
}

} // namespace mpslab
