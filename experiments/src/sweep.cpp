#include "experiments/src/sweep.hpp"

#include "experiments/src/config.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

extern char** environ;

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

std::string folder_safe(const std::string& text) {
  std::string out;
  for (char c : text)
    out += (std::isalnum(static_cast<unsigned char>(c)) ||
            std::string("._=,+-").find(c) != std::string::npos)
               ? c
               : '_';
  return out;
}

bool finished(const fs::path& run) {
  std::ifstream in(run / "summary.json");
  std::stringstream s;
  s << in.rdbuf();
  return s.str().find("\"status\"") != std::string::npos;
}

} // namespace

void parse_shard(const std::string& text, int& k, int& n) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos)
      throw std::invalid_argument("");
    k = std::stoi(text.substr(0, slash));
    n = std::stoi(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw ConfigError(fmt::format("--shard {}: expected k/n, e.g. 2/4", text));
  }
  if (n < 1 || k < 1 || k > n)
    throw ConfigError(fmt::format("--shard {}: expected 1 <= k <= n", text));
}

SweepPlan load_sweep(const std::string& path, const std::vector<std::string>& extra) {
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
  for (auto&& [k, v] : *sweep) {
    const toml::array* list = v.as_array();
    if (!list)
      throw ConfigError(fmt::format("{}: key '{}': expected a list of values", line(v), k.str()));
    if (list->empty())
      throw ConfigError(fmt::format("{}: key '{}': expected a non-empty list", line(v), k.str()));
    plan.keys.emplace_back(k.str());
    values.emplace_back();
    for (const toml::node& x : *list)
      values.back().push_back(&x);
  }
  std::vector<std::map<std::string, std::string>> excluded;
  if (const toml::array* ex = root["exclude"].as_array())
    for (const toml::node& e : *ex) {
      if (!e.is_table())
        throw ConfigError(fmt::format("{}: expected [[exclude]] tables", line(e)));
      std::map<std::string, std::string> match;
      for (auto&& [k, v] : *e.as_table()) {
        if (std::find(plan.keys.begin(), plan.keys.end(), std::string(k.str())) == plan.keys.end())
          throw ConfigError(fmt::format("{}: exclude key '{}' is not swept", line(v), k.str()));
        match[std::string(k.str())] = toml_text(v);
      }
      excluded.push_back(match);
    }

  // Cartesian product, the last key varying fastest.
  std::vector<std::size_t> index(plan.keys.size(), 0);
  while (true) {
    SweepRun run;
    std::map<std::string, std::string> chosen;
    std::string name;
    for (std::size_t a = 0; a < plan.keys.size(); ++a) {
      const toml::node& v = *values[a][index[a]];
      const std::string key = plan.keys[a];
      run.overrides.push_back(key + "=" + toml_text(v));
      run.values.push_back(plain_text(v));
      chosen[key] = toml_text(v);
      if (!name.empty())
        name += ",";
      name += key.substr(key.rfind('.') + 1) + "=" + plain_text(v);
    }
    run.name = folder_safe(name);
    const bool skip = std::any_of(excluded.begin(), excluded.end(), [&](const auto& match) {
      return std::all_of(match.begin(), match.end(),
                         [&](const auto& kv) { return chosen[kv.first] == kv.second; });
    });
    if (!skip)
      plan.runs.push_back(run);
    std::size_t a = plan.keys.size();
    while (a > 0 && ++index[a - 1] == values[a - 1].size())
      index[--a] = 0;
    if (a == 0)
      break;
  }
  // Every combination must make a valid config: unknown keys and wrong types fail before anything
  // runs.
  for (const auto& run : plan.runs) {
    std::vector<std::string> all = run.overrides;
    all.insert(all.end(), extra.begin(), extra.end());
    try {
      load_config(plan.base, all);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("{}: run '{}': {}", path, run.name, e.what()));
    }
  }
  return plan;
}

int run_sweep(const SweepPlan& plan, const SweepOptions& o) {
  const fs::path folder = o.folder.empty() ? fs::path("runs") / plan.name : fs::path(o.folder);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    throw std::invalid_argument(fmt::format("{}: cannot create the sweep folder", folder.string()));
  if (o.jobs > 1 && !std::getenv("OMP_NUM_THREADS"))
    setenv("OMP_NUM_THREADS", "1", 1); // one core per run

  std::map<pid_t, std::string> running;
  int failed = 0, done = 0, skipped = 0;
  auto reap = [&] {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid <= 0)
      return;
    const std::string name = running[pid];
    running.erase(pid);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    failed += !ok;
    ++done;
    std::cout << fmt::format("  [{}] {} {}\n", ok ? "done" : "FAILED", name,
                             ok ? ""
                                : fmt::format("(exit {}, see {}/run.log)",
                                              WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                                              (folder / name).string()));
  };
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    if (static_cast<int>(r % o.shard_count) != o.shard_index - 1)
      continue;
    const SweepRun& run = plan.runs[r];
    const fs::path out = folder / run.name;
    if (finished(out)) {
      ++skipped;
      continue;
    }
    fs::create_directories(out);
    std::vector<std::string> args{o.mpslab, "run", plan.base, "--out", out.string()};
    for (const auto& s : run.overrides)
      args.insert(args.end(), {"--set", s});
    for (const auto& s : o.extra_overrides)
      args.insert(args.end(), {"--set", s});
    args.insert(args.end(), {"--set", "output.progress=false"});
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = (out / "run.log").string();
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    while (static_cast<int>(running.size()) >= o.jobs)
      reap();
    pid_t pid = 0;
    if (posix_spawn(&pid, o.mpslab.c_str(), &actions, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot start " + o.mpslab);
    posix_spawn_file_actions_destroy(&actions);
    running[pid] = run.name;
  }
  while (!running.empty())
    reap();
  std::cout << fmt::format(
      "sweep {}: {} runs in the plan, shard {}/{}: {} ran ({} failed), {} already finished\n",
      plan.name, plan.runs.size(), o.shard_index, o.shard_count, done, failed, skipped);
  write_sweep_results(plan, folder.string());
  std::cout << "results: " << (folder / "results.csv").string() << ", "
            << (folder / "results.md").string() << "\n";
  return failed;
}

} // namespace mpslab
