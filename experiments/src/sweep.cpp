// Running a sweep's plan (sweep.hpp): each missing run of this shard as its own `mpslab run`
// process, --jobs at once, each in its locked folder; SIGINT and SIGTERM are passed on to the runs,
// which write their checkpoints, and the sweep then stops with exit code 130.
#include "experiments/src/sweep.hpp"

#include "experiments/src/config.hpp"
#include "experiments/src/output_files.hpp"
#include "experiments/src/run_folder.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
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

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

volatile std::sig_atomic_t sweep_stop = 0;
extern "C" void request_sweep_stop(int) {
  sweep_stop = 1;
}

// Without SA_RESTART, so that a waitpid() in progress returns at the signal.
void on_stop_signals(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// An exclusive lock on <run>/.sweep.lock, or -1 if another process holds it. The run's process
// inherits the descriptor: the lock lasts as long as the run, even if this sweep dies.
int lock_run(const fs::path& run) {
  const int fd = open((run / ".sweep.lock").c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0)
    throw std::runtime_error(fmt::format("{}: cannot create the lock file ({})",
                                         (run / ".sweep.lock").string(), std::strerror(errno)));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

struct Running {
  std::string name;
  int lock;
};

} // namespace

bool finished_run(const std::string& folder, const std::string& resolved) {
  const fs::path run(folder);
  return slurp(run / "summary.json").find("\"status\"") != std::string::npos &&
         slurp(run / "resolved.toml") == resolved;
}

int run_sweep(const SweepPlan& plan, const SweepOptions& o) {
  const fs::path folder = o.folder.empty() ? fs::path("runs") / plan.name : fs::path(o.folder);
  std::error_code ec;
  if (fs::is_directory(folder, ec) && !run_file_in(folder.string()).empty())
    throw std::invalid_argument(fmt::format(
        "{}: the folder holds a run ({}): expected a sweep folder, or an empty or new one",
        folder.string(), run_file_in(folder.string())));
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    throw std::invalid_argument(
        fmt::format("{}: cannot create the sweep folder ({})", folder.string(),
                    ec ? ec.message() : std::string("a file is in the way")));
  if (o.jobs > 1 && !std::getenv("OMP_NUM_THREADS"))
    setenv("OMP_NUM_THREADS", "1", 1); // one core per run

  sweep_stop = 0;
  on_stop_signals(request_sweep_stop);
  std::map<pid_t, Running> running;
  int failed = 0, done = 0, skipped = 0, elsewhere = 0;
  bool forwarded = false;
  auto reap = [&] {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (sweep_stop && !forwarded) {
      for (const auto& [child, run] : running)
        kill(child, SIGTERM);
      forwarded = true;
    }
    if (pid <= 0)
      return;
    const Running run = running[pid];
    running.erase(pid);
    close(run.lock);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const bool stopped = WIFEXITED(status) && WEXITSTATUS(status) == 130;
    failed += !ok && !stopped;
    ++done;
    std::cout << fmt::format("  [{}] {} {}\n",
                             ok        ? "done"
                             : stopped ? "interrupted"
                                       : "FAILED",
                             run.name,
                             ok ? ""
                                : fmt::format("(exit {}, see {}/run.log)",
                                              WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                                              (folder / run.name).string()));
  };
  for (std::size_t r = 0; r < plan.runs.size() && !sweep_stop; ++r) {
    if (static_cast<int>(r % o.shard_count) != o.shard_index - 1)
      continue;
    const SweepRun& run = plan.runs[r];
    const fs::path out = folder / run.name;
    if (finished_run(out.string(), run.resolved)) {
      ++skipped;
      continue;
    }
    fs::create_directories(out, ec);
    if (ec)
      throw std::runtime_error(
          fmt::format("{}: cannot create the run folder ({})", out.string(), ec.message()));
    while (static_cast<int>(running.size()) >= o.jobs)
      reap();
    if (sweep_stop)
      break;
    const int lock = lock_run(out);
    if (lock < 0) { // another sweep over this folder runs it now
      ++elsewhere;
      std::cout << fmt::format("  [running elsewhere] {}\n", run.name);
      continue;
    }
    if (finished_run(out.string(), run.resolved)) { // finished by another sweep meanwhile
      close(lock);
      ++skipped;
      continue;
    }
    write_file_atomically((out / "sweep_parameters.txt").string(),
                          fmt::format("{}\n", fmt::join(run.overrides, "\n")));
    // A run stopped with a checkpoint of this very config goes on from it; any other starts anew.
    const bool resumable = fs::exists(out / "checkpoint.bin", ec) &&
                           !fs::exists(out / "summary.json", ec) &&
                           slurp(out / "resolved.toml") == run.resolved;
    std::vector<std::string> args{o.mpslab, "run"};
    if (resumable) {
      args.insert(args.end(), {"--resume", out.string()});
    } else {
      args.insert(args.end(), {plan.base, "--out", out.string(), "--overwrite"});
      for (const auto& s : run.overrides)
        args.insert(args.end(), {"--set", s});
      for (const auto& s : o.extra_overrides)
        args.insert(args.end(), {"--set", s});
      args.insert(args.end(), {"--set", "output.progress=false"});
    }
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = (out / "run.log").string();
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int spawned =
        posix_spawn(&pid, o.mpslab.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
      close(lock);
      throw std::runtime_error("cannot start " + o.mpslab);
    }
    running[pid] = {run.name, lock};
  }
  if (sweep_stop && !forwarded) {
    for (const auto& [child, run] : running)
      kill(child, SIGTERM);
    forwarded = true;
  }
  while (!running.empty())
    reap();
  on_stop_signals(SIG_DFL);
  std::cout << fmt::format(
      "sweep {}: {} runs in the plan, shard {}/{}: {} ran ({} failed), {} already finished{}\n",
      plan.name, plan.runs.size(), o.shard_index, o.shard_count, done, failed, skipped,
      elsewhere ? fmt::format(", {} running in another process", elsewhere) : "");
  write_sweep_results(plan, folder.string());
  std::cout << "results: " << (folder / "results.csv").string() << ", "
            << (folder / "results.md").string() << "\n";
  if (sweep_stop) {
    std::cout << "sweep interrupted: the runs wrote their checkpoints; run the sweep again to go "
                 "on\n";
    return -1;
  }
  return failed;
}

} // namespace mpslab
