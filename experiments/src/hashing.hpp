// A 64-bit FNV-1a hash: the checksum of a checkpoint's payload and of the outputs a resumed run
// continues (the time series, soil.csv, the snapshots), and the deterministic suffix of a
// shortened sweep folder name. Not cryptographic: it detects accidents (a changed byte, a cut
// file), not forgery.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace mpslab {

constexpr std::uint64_t fnv1a_64_basis = 0xcbf29ce484222325ULL;

// `h` carries a hash on: fnv1a_64(b, fnv1a_64(a)) == fnv1a_64(a + b).
inline std::uint64_t fnv1a_64(std::string_view bytes, std::uint64_t h = fnv1a_64_basis) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

inline std::string hex64(std::uint64_t h) {
  return fmt::format("{:016x}", h);
}

} // namespace mpslab
