// Checkpoints that cannot lie: the payload's checksum and the config hash in the header refuse a
// changed byte, a cut file or another config; lengths inside the payload are bounded by what is
// left of it, so a corrupt length is refused before anything is allocated.
#include "experiments/src/checkpoint.hpp"
#include "experiments/src/config.hpp"
#include "experiments/src/hashing.hpp"
#include "experiments/src/output_files.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

using namespace mpslab;
using Catch::Matchers::Contains;

namespace {

const char* const minimal = R"(
[geometry]
tank_width = 0.6
tank_height = 0.4
[particles]
l0 = 0.01
[time]
end = 0.1
)";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string refusal(const std::string& path, const RunConfig& config) {
  try {
    read_checkpoint(path, config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("a checkpoint reads back, and a changed byte, a cut or another config is refused",
          "[checkpoint]") {
  const RunConfig config = parse_config(minimal, "minimal.toml");
  const std::string path =
      (std::filesystem::temp_directory_path() / "mpslab_integrity_checkpoint.bin").string();
  StateWriter state;
  state.put(std::vector<double>{1.0, 2.0, 3.0});
  state.put(std::string("soil"));
  write_checkpoint(path, config, state);
  StateReader in = read_checkpoint(path, config);
  std::vector<double> values;
  std::string word;
  in.get(values);
  in.get(word);
  CHECK(values == std::vector<double>{1.0, 2.0, 3.0});
  CHECK(word == "soil");
  CHECK(in.done());

  const std::string good = slurp(path);
  for (std::size_t at : {good.size() / 2, good.size() - 1}) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    spit(path, bad);
    CHECK_THAT(refusal(path, config),
               Contains("checksum mismatch") && Contains("mpslab_integrity_checkpoint.bin"));
  }
  spit(path, good.substr(0, good.size() - 8));
  CHECK_THAT(refusal(path, config), Contains("truncated"));
  spit(path, good);
  const RunConfig other = parse_config(minimal, "minimal.toml", {"time.end=0.2"});
  CHECK_THAT(refusal(path, other), Contains("another config"));
  std::remove(path.c_str());
}

TEST_CASE("absurd lengths in a checkpoint payload are refused as corrupt", "[checkpoint]") {
  StateWriter out;
  out.put(std::numeric_limits<std::size_t>::max()); // a string of 2^64 - 1 bytes
  out.put(std::uint64_t{0});
  std::string s;
  StateReader strings(out.bytes());
  CHECK_THROWS_WITH(strings.get(s), Contains("checkpoint is corrupt"));
  std::vector<double> v;
  StateReader vectors(out.bytes());
  CHECK_THROWS_WITH(vectors.get(v), Contains("checkpoint is corrupt"));
  StateWriter three;
  three.put(std::size_t{3}); // three doubles announced, one present
  three.put(1.0);
  StateReader short_vector(three.bytes());
  CHECK_THROWS_WITH(short_vector.get(v), Contains("checkpoint is corrupt"));
}

TEST_CASE("the hash of what a run wrote carries on across writes and matches the file's prefix",
          "[checkpoint]") {
  CHECK(fnv1a_64("timeseries.csv row 2\n", fnv1a_64("t,dt\n")) ==
        fnv1a_64("t,dt\ntimeseries.csv row 2\n"));
  const std::string path =
      (std::filesystem::temp_directory_path() / "mpslab_integrity_prefix.csv").string();
  spit(path, "t,dt\n0,0\n0.001,0.001\n");
  CHECK(file_prefix_hash(path, 9) == fnv1a_64("t,dt\n0,0\n"));
  CHECK(file_prefix_hash(path, 0) == fnv1a_64(""));
  CHECK_THROWS_WITH(file_prefix_hash(path, 1000),
                    Contains("mpslab_integrity_prefix.csv") && Contains("first 1000 bytes"));
  std::remove(path.c_str());
}
