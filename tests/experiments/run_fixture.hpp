// Whole runs for the experiment tests: one config of experiments/ with --set overrides, run into
// <build>/test_runs/<name> on one OpenMP thread, its summary.json returned.
#pragma once

#include "experiments/src/config.hpp"
#include "experiments/src/runner.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <omp.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mpslab::test_runs {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The runs here have a few hundred to a few thousand particles: one OpenMP thread each. ctest runs
// two tests at once on the 2 cores, and two threads per run would oversubscribe them (measured: the
// coarse hydrostatic test 149 s instead of about 25 s).
class OneThread {
public:
  OneThread() : before_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(before_); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;

private:
  int before_;
};

inline nlohmann::json run(const std::string& name, const std::vector<std::string>& overrides,
                          const std::string& experiment = "dam_break") {
  const OneThread one_thread;
  // "name" is experiments/name/name.toml, "folder/config" is experiments/folder/config.toml
  const std::string config =
      std::string(MPSLAB_SOURCE_DIR) + "/experiments/" +
      (experiment.find('/') == std::string::npos ? experiment + "/" + experiment : experiment) +
      ".toml";
  RunConfig c = load_config(config, overrides);
  c.output.progress = false;
  const std::string folder = std::string(MPSLAB_BINARY_DIR) + "/test_runs/" + name;
  std::filesystem::remove_all(folder);
  const RunOutcome outcome = run_simulation(c, folder);
  INFO(outcome.message);
  REQUIRE(outcome.exit_code == 0);
  return nlohmann::json::parse(slurp(std::filesystem::path(folder) / "summary.json"));
}

inline std::vector<std::string> operator+(std::vector<std::string> a,
                                          const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

} // namespace mpslab::test_runs
