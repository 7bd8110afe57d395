#include "experiments/src/run_folder.hpp"

#include "experiments/src/json_text.hpp"
#include "experiments/src/output_files.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace mpslab {
namespace fs = std::filesystem;
namespace {

const char* const run_files[] = {"summary.json", "checkpoint.bin", "resolved.toml",
                                 "timeseries.csv"};

// Outputs a run writes (removed before a new run in the same folder); run.log is the sweep's.
bool run_output(const std::string& name) {
  for (const char* f : run_files)
    if (name == f)
      return true;
  return name == "soil.csv" || name == "snapshot.pvd" || name.ends_with(".partial") ||
         (name.rfind("snapshot_", 0) == 0 && name.ends_with(".vtu")) ||
         (name.rfind("ppe_", 0) == 0 && name.ends_with(".mtx"));
}

} // namespace

std::string run_file_in(const std::string& folder) {
  std::error_code ec;
  for (const char* f : run_files)
    if (fs::exists(fs::path(folder) / f, ec))
      return f;
  // Snapshots or soil records without the files above (a run whose other files were moved away)
  // are still a run's data: a new run would delete them.
  std::string found;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (run_output(name) && !name.ends_with(".partial") && (found.empty() || name < found))
      found = name;
  }
  return found;
}

FolderLock::FolderLock(const std::string& folder) {
  fd_ = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0)
    throw InputError(
        fmt::format("{}: cannot open the run folder ({})", folder, std::strerror(errno)));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw InputError(fmt::format("{}: another mpslab process is running in this folder: "
                                   "expected it to finish first, or another --out",
                                   folder));
    // A file system without locks (NFS mounted with nolock): the run goes on unguarded.
    std::cerr << fmt::format("warning: {}: cannot lock the run folder ({}): nothing stops a second "
                             "process from writing in it\n",
                             folder, std::strerror(error));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0)
    close(fd_);
}

void check_new_run_folder(const std::string& folder, bool overwrite) {
  std::error_code ec;
  if (fs::is_symlink(folder, ec) && !fs::exists(folder, ec))
    throw InputError(fmt::format("{}: cannot create the run folder (a symbolic link to {}, which "
                                 "does not exist): expected a new name, a folder, or a link to one",
                                 folder, fs::read_symlink(folder, ec).string()));
  if (!fs::exists(folder, ec)) {
    // The nearest existing ancestor must be a folder, or the run folder cannot be made.
    fs::path up = fs::absolute(folder, ec).parent_path();
    while (!up.empty() && !fs::exists(up, ec) && up != up.parent_path())
      up = up.parent_path();
    if (!up.empty() && fs::exists(up, ec) && !fs::is_directory(up, ec))
      throw InputError(fmt::format("{}: cannot create the run folder ({} is a file, not a folder)",
                                   folder, up.string()));
    if (!up.empty() && access(up.c_str(), W_OK | X_OK) != 0)
      throw InputError(fmt::format("{}: cannot create the run folder in {} ({})", folder,
                                   up.string(), std::strerror(errno)));
    return;
  }
  if (!fs::is_directory(folder, ec))
    throw InputError(
        fmt::format("{}: cannot create the run folder (a file is in the way)", folder));
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(
        fmt::format("{}: cannot write in the run folder ({})", folder, std::strerror(errno)));
  const std::string held = run_file_in(folder);
  if (!held.empty() && !overwrite)
    throw InputError(fmt::format(
        "{}: the folder holds a run ({}): expected an empty or new folder; give --overwrite to "
        "replace that run, or --resume {} to continue it",
        folder, held, folder));
}

void prepare_new_run_folder(const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    throw InputError(fmt::format("{}: cannot create the run folder ({})", folder,
                                 ec ? ec.message() : "a file is in the way"));
  // An old summary would make this run look complete: it goes first.
  fs::remove(fs::path(folder) / "summary.json", ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("{}/summary.json: cannot remove the old summary ({})", folder, ec.message()));
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (run_output(name) && !entry.is_directory()) {
      fs::remove(entry.path(), ec);
      if (ec)
        throw std::runtime_error(fmt::format("{}: cannot remove the old run's file ({})",
                                             entry.path().string(), ec.message()));
    }
  }
}

ResumeFrom check_resume_folder(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(fmt::format("--resume {}: no such run folder", folder));
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(fmt::format("--resume {}: cannot write in the run folder ({})", folder,
                                 std::strerror(errno)));
  auto has = [&](const char* f) { return fs::exists(fs::path(folder) / f, ec); };
  if (!has("checkpoint.bin") && !has("timeseries.csv") && !has("summary.json"))
    return ResumeFrom::start;
  // A complete run has nothing to resume: going on from its last checkpoint would remove its
  // summary and write its tail again.
  std::ifstream summary(fs::path(folder) / "summary.json");
  const nlohmann::json status = nlohmann::json::parse(summary, nullptr, false);
  if (status.is_object() && status.value("status", "") == "completed")
    throw InputError(fmt::format("--resume {}: the run is complete (summary.json says "
                                 "\"completed\"): expected an interrupted or failed run",
                                 folder));
  for (const char* f : {"checkpoint.bin", "timeseries.csv"}) {
    const fs::path p = fs::path(folder) / f;
    if (!fs::is_regular_file(p, ec))
      throw InputError(fmt::format(
          "{}: missing, expected the {} of the interrupted run", p.string(),
          std::string(f) == "checkpoint.bin" ? "checkpoint to resume from" : "time series"));
  }
  return ResumeFrom::checkpoint;
}

std::string default_run_folder(const std::string& config_name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", std::gmtime(&now));
  return fmt::format("runs/{}-{}", config_name, stamp);
}

bool write_failure_summary(const std::string& folder, const std::string& config_name,
                           const std::string& reason) {
  try {
    const nlohmann::json summary = {
        {"status", "failed"}, {"reason", reason}, {"config", config_name}};
    write_file_atomically(folder + "/summary.json", valid_utf8(summary).dump(2) + "\n");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void check_written_prefix(const std::string& path, std::uintmax_t bytes, std::uint64_t hash,
                          const std::string& contents) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec)
    throw InputError(
        fmt::format("{}: missing, expected {} of the interrupted run", path, contents));
  if (size < bytes)
    throw InputError(fmt::format("{}: {} bytes, shorter than the {} bytes the checkpoint had "
                                 "written: expected the file as the interrupted run left it",
                                 path, size, bytes));
  if (file_prefix_hash(path, bytes) != hash)
    throw InputError(fmt::format("{}: its first {} bytes differ from those the checkpoint had "
                                 "written (the FNV-1a hashes differ): expected the file as the "
                                 "interrupted run left it",
                                 path, bytes));
}

} // namespace mpslab
