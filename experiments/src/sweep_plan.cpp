// Reading a sweep file into its plan (sweep.hpp): the axes, their values (no value twice, compared
// as numbers where they are numbers), the [[exclude]] tables (each must match a combination), the
// combination count (bounded before anything is expanded), the folder names (shortened with a hash
// when too long), the resolved config of every run (no two alike, no --set of a swept key), and
// each run's particles, soil and memory checked as the run would check them.
#include "experiments/src/config.hpp"
#include "experiments/src/hashing.hpp"
#include "experiments/src/run_folder.hpp"
#include "experiments/src/sweep.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace mpslab {
namespace fs = std::filesystem;
namespace {

std::string toml_text(const toml::node& node) {
  std::ostringstream out;
  node.visit([&](const auto& v) { out << v; });
  return out.str();
}

std::string plain_text(const toml::node& node) {
  if (const auto* s = node.as_string())
    return s->get();
  if (const auto* f = node.as_floating_point())
    return fmt::format("{}", f->get()); // the shortest form: 0.005, not 0.0050000000000000001
  return toml_text(node);
}

// Two values are the same when they are equal numbers (0.02 and 2e-2, 1 and 1.0) or have the same
// TOML text.
bool same_value(const toml::node& a, const toml::node& b) {
  if (a.is_number() && b.is_number())
    return a.value<double>() == b.value<double>();
  return a.type() == b.type() && toml_text(a) == toml_text(b);
}

std::string folder_safe(const std::string& text) {
  std::string out;
  for (char c : text)
    out += (std::isalnum(static_cast<unsigned char>(c)) ||
            std::string("._=,+-").find(c) != std::string::npos)
               ? c
               : '_';
  // A name within the filesystem's limit (255 bytes): a long one keeps its start and gets the hash
  // of the whole, so it stays unique and the same on every run of the sweep.
  if (out.size() > max_run_folder_name)
    out = out.substr(0, max_run_folder_name - 18) + "~" + hex64(fnv1a_64(out)).substr(0, 16);
  return out;
}

// What the particles, the soil and the memory of a run depend on: runs that agree here share the
// checks of check_run (run_setup.hpp's check_run_inputs).
std::string scenario_key(const RunConfig& c) {
  RunConfig key;
  key.source_path = c.source_path;
  key.gravity = c.gravity;
  key.geometry = c.geometry;
  key.particles = c.particles;
  key.fluid = c.fluid;
  key.soil = c.soil;
  key.dem = c.dem;
  key.policies.re_lap = c.policies.re_lap;
  return to_toml(key);
}

struct Exclusion {
  std::vector<std::pair<std::size_t, const toml::node*>> match; // axis, value
  std::string where;
  std::size_t hits = 0;
};

} // namespace

void parse_shard(const std::string& text, int& k, int& n) {
  auto whole = [&](std::string_view s, int& out) {
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && error == std::errc{} && end == s.data() + s.size();
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos || !whole(std::string_view(text).substr(0, slash), k) ||
      !whole(std::string_view(text).substr(slash + 1), n))
    throw ConfigError(fmt::format("--shard {}: expected k/n with whole numbers, e.g. 2/4", text));
  if (n < 1 || k < 1 || k > n)
    throw ConfigError(fmt::format("--shard {}: expected 1 <= k <= n", text));
}

SweepPlan load_sweep(const std::string& path, const std::vector<std::string>& extra,
                     std::ostream* log, const std::function<void(const RunConfig&)>& check_run) {
  if (!fs::is_regular_file(path))
    throw ConfigError(fmt::format("{}: no such sweep file", path));
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ConfigError(
        fmt::format("{}:{}: TOML syntax error: {}", path, e.source().begin.line, e.description()));
  }
  auto line = [&](const toml::node& n) {
    return fmt::format("{}:{}", path, n.source().begin.line);
  };
  for (auto&& [k, v] : root)
    if (k != "base" && k != "sweep" && k != "exclude")
      throw ConfigError(fmt::format("{}: key '{}': unknown key, expected base, sweep or exclude",
                                    line(v), k.str()));
  SweepPlan plan;
  plan.name = fs::path(path).stem().string();
  if (plan.name.ends_with(".sweep"))
    plan.name.resize(plan.name.size() - 6);
  const auto base = root["base"].value<std::string>();
  if (!base)
    throw ConfigError(
        fmt::format("{}: missing required key 'base' (the base config, a string)", path));
  plan.base = (fs::path(path).parent_path() / *base).lexically_normal().string();
  const toml::table* sweep = root["sweep"].as_table();
  if (!sweep || sweep->empty())
    throw ConfigError(fmt::format("{}: expected a [sweep] table of key = [values]", path));

  std::vector<std::vector<const toml::node*>> values;
  double combinations = 1.0;
  for (auto&& [k, v] : *sweep) {
    const toml::array* list = v.as_array();
    if (!list)
      throw ConfigError(fmt::format("{}: key '{}': expected a list of values", line(v), k.str()));
    if (list->empty())
      throw ConfigError(fmt::format("{}: key '{}': expected a non-empty list", line(v), k.str()));
    plan.keys.emplace_back(k.str());
    values.emplace_back();
    for (const toml::node& x : *list) {
      for (const toml::node* earlier : values.back())
        if (same_value(*earlier, x))
          throw ConfigError(fmt::format("{}: key '{}': the value {} is given twice (equal as "
                                        "numbers or as text): expected distinct values",
                                        line(x), k.str(), plain_text(x)));
      values.back().push_back(&x);
    }
    combinations *= static_cast<double>(list->size());
  }
  if (log)
    *log << fmt::format("sweep {}: {:.0f} combinations of {} keys\n", plan.name, combinations,
                        plan.keys.size());
  if (combinations > max_sweep_runs)
    throw ConfigError(fmt::format("{}: the sweep has {:.0f} combinations, more than the limit of "
                                  "{}: expected fewer keys or values (or split it into sweeps)",
                                  path, combinations, max_sweep_runs));

  std::vector<Exclusion> excluded;
  if (const toml::node* ex = root.get("exclude")) {
    const toml::array* list = ex->as_array();
    if (!list || !list->is_array_of_tables())
      throw ConfigError(fmt::format("{}: key 'exclude': expected [[exclude]] tables (an array of "
                                    "tables, each a combination to leave out), got {}",
                                    line(*ex),
                                    ex->is_table() ? "a single [exclude] table" : "another type"));
    for (const toml::node& e : *list) {
      Exclusion exclusion{{}, line(e), 0};
      if (e.as_table()->empty())
        throw ConfigError(fmt::format("{}: an empty [[exclude]] table: expected swept keys and "
                                      "values",
                                      line(e)));
      for (auto&& [k, v] : *e.as_table()) {
        const auto axis = std::find(plan.keys.begin(), plan.keys.end(), std::string(k.str()));
        if (axis == plan.keys.end())
          throw ConfigError(fmt::format("{}: exclude key '{}' is not swept", line(v), k.str()));
        exclusion.match.emplace_back(axis - plan.keys.begin(), &v);
      }
      excluded.push_back(exclusion);
    }
  }

  // Cartesian product, the last key varying fastest.
  std::vector<std::size_t> index(plan.keys.size(), 0);
  std::set<std::string> names;
  while (true) {
    bool skip = false;
    for (Exclusion& e : excluded)
      if (std::all_of(e.match.begin(), e.match.end(), [&](const auto& m) {
            return same_value(*values[m.first][index[m.first]], *m.second);
          })) {
        ++e.hits;
        skip = true;
      }
    if (!skip) {
      SweepRun run;
      std::string name;
      for (std::size_t a = 0; a < plan.keys.size(); ++a) {
        const toml::node& v = *values[a][index[a]];
        const std::string& key = plan.keys[a];
        run.overrides.push_back(key + "=" + toml_text(v));
        run.values.push_back(plain_text(v));
        if (!name.empty())
          name += ',';
        name += key.substr(key.rfind('.') + 1) + "=" + plain_text(v);
      }
      run.name = folder_safe(name);
      if (!names.insert(run.name).second)
        throw ConfigError(fmt::format("{}: two runs would share the folder '{}': expected values "
                                      "that differ in their folder names",
                                      path, run.name));
      plan.runs.push_back(run);
    }
    std::size_t a = plan.keys.size();
    while (a > 0 && ++index[a - 1] == values[a - 1].size())
      index[--a] = 0;
    if (a == 0)
      break;
  }
  for (const Exclusion& e : excluded)
    if (e.hits == 0)
      throw ConfigError(fmt::format("{}: this [[exclude]] matches no combination of the sweep: "
                                    "expected values that the [sweep] lists hold",
                                    e.where));
  // A --set of a key swept over several values would make all of them the same run (a single value
  // may be overridden: the reports name it "V in the sweep, W used").
  for (const auto& e : extra) {
    const std::string key = e.substr(0, e.find('='));
    const auto axis = std::find(plan.keys.begin(), plan.keys.end(), key);
    if (axis != plan.keys.end() && values[axis - plan.keys.begin()].size() > 1)
      throw ConfigError(fmt::format("--set {}: {} sweeps '{}': expected the key in [sweep] or in "
                                    "--set, not both",
                                    e, path, key));
  }
  // Every combination must make a valid config: unknown keys and wrong types fail before anything
  // runs. Its resolved config is what a finished run must have been run with to be reused; two
  // runs with one resolved config would compute the same thing twice.
  std::map<std::string, std::string> run_of_config;
  std::set<std::string> checked_scenarios;
  for (auto& run : plan.runs) {
    std::vector<std::string> all = run.overrides;
    all.insert(all.end(), extra.begin(), extra.end());
    all.push_back("output.progress=false");
    try {
      const RunConfig config = load_config(plan.base, all);
      run.resolved = to_toml(config);
      // The particles, the soil and the memory are checked once per scenario, as a run would.
      if (check_run && checked_scenarios.insert(scenario_key(config)).second)
        check_run(config);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("{}: run '{}': {}", path, run.name, e.what()));
    } catch (const InputError& e) {
      throw ConfigError(fmt::format("{}: run '{}': {}", path, run.name, e.what()));
    }
    const auto [same, fresh] = run_of_config.emplace(run.resolved, run.name);
    if (!fresh)
      throw ConfigError(fmt::format("{}: runs '{}' and '{}' resolve to the same config (a swept "
                                    "value that the base config or a --set overrides?): expected "
                                    "every combination to be a different run",
                                    path, same->second, run.name));
  }
  return plan;
}

} // namespace mpslab
