#include "experiments/src/checkpoint.hpp"

#include "experiments/src/output_files.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace mpslab {
namespace {

constexpr std::uint64_t magic = 0x4b43424c5350534dULL; // "MSPSLBCK"
constexpr std::uint32_t version = 2; // 2: the run record keeps the neighbour pairs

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
}

void write_checkpoint(const std::string& path, const RunConfig& config, const StateWriter& state) {
  StateWriter header;
  header.put(magic);
  header.put(version);
  header.put(to_toml(config));
  write_file_atomically(path, header.bytes() + state.bytes());
}

StateReader read_checkpoint(const std::string& path, const RunConfig& config) {
  std::ifstream file(path, std::ios::binary);
  if (!file)
    throw std::invalid_argument(fmt::format("{}: cannot read the checkpoint", path));
  std::stringstream bytes;
  bytes << file.rdbuf();
  StateReader in(bytes.str());
  try {
    std::uint64_t m = 0;
    std::uint32_t v = 0;
    std::string written_config;
    in.get(m);
    if (m != magic)
      throw std::invalid_argument("not an mpslab checkpoint");
    in.get(v);
    if (v != version)
      throw std::invalid_argument(
          fmt::format("checkpoint format {} (this build reads {})", v, version));
    in.get(written_config);
    if (written_config != to_toml(config))
      throw std::invalid_argument(
          "the checkpoint was written with another config than this folder's resolved.toml");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(fmt::format("{}: {}", path, e.what()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", path, e.what()));
  }
  return in;
}

} // namespace mpslab
