// The run folder's life before and after a run (docs/architecture.md "Config, runs, outputs"):
// what may be written where, checked before anything is written or deleted.
//   - A new run (`--out DIR`) refuses a folder that holds a run (resolved.toml, summary.json,
//     checkpoint.bin, timeseries.csv, or any other output of a run) unless overwrite is given; the
//     old run's outputs are removed only after every input has been validated.
//   - A resumed run needs resolved.toml, checkpoint.bin and timeseries.csv, and is refused when it
//     is complete; nothing is touched before the checkpoint has been read and checked.
//   - One process at a time writes a run folder (FolderLock).
//   - A failure after the folder was chosen always leaves a summary.json with "status": "failed".
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace mpslab {

// Bad input found once the config has been read (a particle file, the soil, a checkpoint, the
// folder): exit code 2, nothing written.
class InputError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

// An exclusive lock on a run folder (flock on the folder itself) for as long as the object lives:
// two processes never write one run folder at once. Throws InputError when the folder cannot be
// opened or another process holds the lock (on a file system without locks it warns and goes on).
// Run processes a sweep starts take it too.
class FolderLock {
public:
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

private:
  int fd_ = -1;
};

// The default folder: runs/<config name>-<UTC timestamp>/.
std::string default_run_folder(const std::string& config_name);

// The file that makes a folder hold a run (resolved.toml, summary.json, checkpoint.bin,
// timeseries.csv, or a snapshot, soil.csv or a PPE dump); empty if it holds none.
std::string run_file_in(const std::string& folder);

// Throws InputError if `folder` cannot become a new run's folder: a file is in the way, or it
// holds a run and overwrite is false. Touches nothing.
void check_new_run_folder(const std::string& folder, bool overwrite);

// Creates the folder and removes every output of a previous run (summary.json first, so the
// folder never looks complete); throws std::runtime_error naming what failed.
void prepare_new_run_folder(const std::string& folder);

// How a run folder resumes: from its checkpoint, or from the start when the run was stopped before
// it wrote any output (no checkpoint.bin, timeseries.csv or summary.json: an interruption during
// start-up or the dry settling). Throws InputError when it cannot resume (no folder, or a
// checkpoint without its time series). Touches nothing.
enum class ResumeFrom { checkpoint, start };
ResumeFrom check_resume_folder(const std::string& folder);

// Throws InputError unless the file at `path`, which the checkpoint saw at `bytes` bytes with the
// FNV-1a hash `hash` of them, still starts with those bytes: it may have grown, not shrunk or
// changed. `contents` says what the file holds, for the message when it is missing.
void check_written_prefix(const std::string& path, std::uintmax_t bytes, std::uint64_t hash,
                          const std::string& contents);

// A summary.json with "status": "failed", the reason and the config name, for a failure before the
// run record exists. Never throws: returns false when even this cannot be written.
bool write_failure_summary(const std::string& folder, const std::string& config_name,
                           const std::string& reason);

} // namespace mpslab
