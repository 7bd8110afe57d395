// libFuzzer harness for the particle-file reader (tests/fuzz/README.md). Every input must either
// give a cloud or throw ParticleFileError; anything else (another exception type, a crash,
// undefined behaviour) is a finding. A cloud that is read must hold what the reader promises:
// finite values, diameters and densities > 0.
#include "experiments/src/particle_file.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  mpslab::ParticleCloud<2> cloud;
  try {
    cloud = mpslab::read_particle_file(in, "fuzz.csv");
  } catch (const mpslab::ParticleFileError&) {
    return 0; // the documented error: a bad particle file
  }
  if (cloud.empty()) {
    std::fprintf(stderr, "an empty cloud was accepted\n");
    std::abort();
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const bool ok = cloud.position[i].allFinite() && cloud.velocity[i].allFinite() &&
                    cloud.diameter[i] > 0 && std::isfinite(cloud.diameter[i]) &&
                    cloud.density[i] > 0 && std::isfinite(cloud.density[i]);
    if (!ok) {
      std::fprintf(stderr, "particle %zu accepted with a non-finite or non-positive value\n", i);
      std::abort();
    }
  }
  return 0;
}
