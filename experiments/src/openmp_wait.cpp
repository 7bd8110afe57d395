#include "experiments/src/openmp_wait.hpp"

#include <cstdlib>
#include <string>

namespace mpslab {

std::string openmp_wait_policy() {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  std::string out;
  if (policy)
    out = std::string("OMP_WAIT_POLICY=") + policy;
  if (spin)
    out += (out.empty() ? "" : ", ") + std::string("GOMP_SPINCOUNT=") + spin;
  return out.empty() ? "libgomp's default (spin about 300,000 times, then sleep)" : out;
}

} // namespace mpslab
