// Run-folder writers: atomic file writes (temp name, then rename: a partial file never looks
// complete), VTK XML snapshots (.vtu, one .pvd series that ParaView opens), and the time-series
// CSV.
#pragma once

#include "operators/particle_cloud.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace mpslab {

// Throws std::runtime_error naming the file and the cause when any step fails (open, write, flush,
// close, rename); the temporary file is then removed.
void write_file_atomically(const std::string& path, const std::string& content);

// "<path>: <what> (<strerror(errno)>)", for a failed stream operation.
std::string write_error(const std::string& path, const char* what);

// Resuming a file a checkpoint had written: cuts it back to its first `bytes` bytes and opens it
// for appending; throws std::runtime_error naming the file when either step fails.
void reopen_for_append(const std::string& path, std::uintmax_t bytes, std::ofstream& out);

struct ScalarField {
  std::string name;
  std::vector<double> values;
};

// Writes <folder>/<stem>_<index>.vtu with every particle field plus `extra` scalars, and rewrites
// the .pvd series.
class SnapshotWriter {
public:
  SnapshotWriter(std::string folder, std::string stem)
      : folder_(std::move(folder)), stem_(std::move(stem)) {}
  void write(const ParticleCloud<2>& cloud, double time,
             const std::vector<ScalarField>& extra = {});
  std::size_t count() const { return entries_.size(); }
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  // The FNV-1a hash of each snapshot file as written (hashing.hpp), for the checkpoint.
  const std::vector<std::uint64_t>& hashes() const { return hashes_; }
  void restore(std::vector<std::pair<double, std::string>> entries,
               std::vector<std::uint64_t> hashes) {
    entries_ = std::move(entries);
    hashes_ = std::move(hashes);
  }

private:
  std::string folder_, stem_;
  std::vector<std::pair<double, std::string>> entries_;
  std::vector<std::uint64_t> hashes_;
};

// The FNV-1a hash of the first `bytes` bytes of a file; throws std::invalid_argument naming the
// file when it cannot be read that far.
std::uint64_t file_prefix_hash(const std::string& path, std::uintmax_t bytes);

// A CSV with a fixed header; values that do not apply are written as NaN, never made up. Every
// write, flush and the close are checked: a failure throws std::runtime_error naming the file.
class TimeSeriesWriter {
public:
  TimeSeriesWriter(const std::string& path, std::vector<std::string> columns);
  // Resumes a file: keeps its first `bytes` bytes (what a checkpoint had written, of FNV-1a hash
  // `hash`) and appends.
  TimeSeriesWriter(const std::string& path, std::vector<std::string> columns, std::uintmax_t bytes,
                   std::uint64_t hash);
  std::uintmax_t bytes_written();
  // The FNV-1a hash of everything written to the file (hashing.hpp), for the checkpoint.
  std::uint64_t hash() const { return hash_; }
  void write(const std::vector<double>& values);
  void flush();
  void close();
  const std::vector<std::string>& columns() const { return columns_; }

private:
  void check(const char* what);
  std::string path_;
  std::ofstream out_;
  std::vector<std::string> columns_;
  std::uint64_t hash_;
};

} // namespace mpslab
