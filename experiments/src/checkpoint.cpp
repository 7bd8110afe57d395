#include "experiments/src/checkpoint.hpp"

#include "experiments/src/hashing.hpp"
#include "experiments/src/output_files.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace mpslab {
namespace {

constexpr std::uint64_t magic = 0x4b43424c5350534dULL; // "MSPSLBCK"
// 2: the run record keeps the neighbour pairs; 3: the payload's size and checksum, and the hash of
// the resolved config, in the header; 4: the hashes of the time series, soil.csv and snapshots
// written so far.
constexpr std::uint32_t version = 5;

// magic, version, payload size, payload checksum, config hash.
constexpr std::size_t header_size = 8 + 4 + 8 + 8 + 8;

template <class T>
T read_at(const std::string& bytes, std::size_t at) {
  T value{};
  std::memcpy(&value, bytes.data() + at, sizeof(T));
  return value;
}

} // namespace

// Every array of the cloud, in one list for both directions.
template <class Archive, class Cloud>
void cloud_fields(Archive& a, Cloud& c) {
  a.io(c.kind, c.diameter, c.density, c.position, c.velocity, c.pressure, c.angular_velocity,
       c.group);
}

void save_cloud(StateWriter& out, const ParticleCloud<2>& cloud) {
  cloud_fields(out, cloud);
}

void load_cloud(StateReader& in, ParticleCloud<2>& cloud) {
  cloud_fields(in, cloud);
  const std::size_t n = cloud.kind.size();
  for (const std::size_t size :
       {cloud.diameter.size(), cloud.density.size(), cloud.position.size(), cloud.velocity.size(),
        cloud.pressure.size(), cloud.angular_velocity.size(), cloud.group.size()})
    if (size != n)
      throw std::runtime_error("checkpoint is corrupt (particle arrays of different lengths)");
  for (const ParticleKind k : cloud.kind)
    if (static_cast<int>(k) > static_cast<int>(ParticleKind::dummy))
      throw std::runtime_error("checkpoint is corrupt (an unknown particle kind)");
}

void write_checkpoint(const std::string& path, const RunConfig& config, const StateWriter& state) {
  StateWriter payload;
  const std::string resolved = to_toml(config);
  payload.put(resolved);
  std::string bytes = payload.bytes() + state.bytes();
  StateWriter header;
  header.put(magic);
  header.put(version);
  header.put(static_cast<std::uint64_t>(bytes.size()));
  header.put(fnv1a_64(bytes));
  header.put(fnv1a_64(resolved));
  write_file_atomically(path, header.bytes() + bytes);
}

StateReader read_checkpoint(const std::string& path, const RunConfig& config) {
  auto refuse = [&](const std::string& why) {
    return std::invalid_argument(fmt::format("{}: {}", path, why));
  };
  std::ifstream file(path, std::ios::binary);
  if (!file)
    throw refuse("cannot read the checkpoint");
  std::stringstream buffer;
  buffer << file.rdbuf();
  if (file.bad())
    throw refuse("cannot read the checkpoint (read error)");
  const std::string bytes = buffer.str();
  if (bytes.empty())
    throw refuse("the checkpoint is empty (0 bytes), expected an mpslab checkpoint");
  if (bytes.size() < 8 || read_at<std::uint64_t>(bytes, 0) != magic)
    throw refuse("not an mpslab checkpoint (no magic word at the start)");
  if (bytes.size() < header_size)
    throw refuse(fmt::format("the checkpoint is truncated ({} bytes, its header alone is {})",
                             bytes.size(), header_size));
  const auto v = read_at<std::uint32_t>(bytes, 8);
  if (v != version)
    throw refuse(fmt::format("checkpoint format {}, this build reads format {}", v, version));
  const auto size = read_at<std::uint64_t>(bytes, 12);
  const auto checksum = read_at<std::uint64_t>(bytes, 20);
  const auto config_hash = read_at<std::uint64_t>(bytes, 28);
  if (size != bytes.size() - header_size)
    throw refuse(fmt::format("the checkpoint is {} (its header gives {} bytes of payload, the file "
                             "has {})",
                             size > bytes.size() - header_size ? "truncated" : "too long", size,
                             bytes.size() - header_size));
  const std::string_view payload(bytes.data() + header_size, bytes.size() - header_size);
  if (fnv1a_64(payload) != checksum)
    throw refuse(fmt::format("the checkpoint is corrupt: checksum mismatch (stored {}, computed "
                             "{}); expected the file as written",
                             hex64(checksum), hex64(fnv1a_64(payload))));
  const std::string resolved = to_toml(config);
  StateReader in{std::string(payload)};
  std::string written_config;
  try {
    in.get(written_config);
  } catch (const std::runtime_error& e) {
    throw refuse(e.what());
  }
  if (written_config != resolved)
    throw refuse("the checkpoint was written with another config than this folder's "
                 "resolved.toml (the config hashes differ)");
  // The payload (checked above) holds this very config: a hash that disagrees is a damaged header.
  if (config_hash != fnv1a_64(resolved))
    throw refuse("the checkpoint's header is corrupt: its config hash does not match the config "
                 "its payload holds");
  return in;
}

} // namespace mpslab
