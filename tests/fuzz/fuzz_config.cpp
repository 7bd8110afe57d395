// libFuzzer harness for the config parser (tests/fuzz/README.md). The input is a TOML config,
// optionally preceded by lines "@set section.key=value" that are applied as --set overrides. Every
// input must either parse or throw ConfigError; anything else (another exception type, a crash,
// undefined behaviour) is a finding. A config that parses must survive the round trip through
// resolved.toml (to_toml, then parse_config again).
#include "experiments/src/config.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  const std::string prefix = "@set ";
  while (text.compare(0, prefix.size(), prefix) == 0) {
    const auto end = text.find('\n');
    overrides.push_back(
        text.substr(prefix.size(), end == std::string::npos ? end : end - prefix.size()));
    text = end == std::string::npos ? std::string() : text.substr(end + 1);
  }
  mpslab::RunConfig config;
  try {
    config = mpslab::parse_config(text, "fuzz.toml", overrides);
  } catch (const mpslab::ConfigError&) {
    return 0; // the documented error: a bad config
  }
  const std::string resolved = mpslab::to_toml(config);
  try {
    mpslab::parse_config(resolved, "resolved.toml");
  } catch (const mpslab::ConfigError& e) {
    std::fprintf(stderr, "accepted config does not round-trip through resolved.toml: %s\n%s\n",
                 e.what(), resolved.c_str());
    std::abort();
  }
  return 0;
}
