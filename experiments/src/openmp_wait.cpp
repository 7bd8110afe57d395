#include "experiments/src/openmp_wait.hpp"

#include <cstdlib>
#include <string>
#include <unistd.h>

namespace mpslab {
namespace {

constexpr const char* set_by_mpslab = "MPSLAB_SET_GOMP_SPINCOUNT";

} // namespace

void prefer_short_openmp_spin(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr)
    return;
  if (setenv("GOMP_SPINCOUNT", "1000", 1) != 0 || setenv(set_by_mpslab, "1", 1) != 0)
    return;
  execv("/proc/self/exe", argv); // returns only on failure: go on with libgomp's default
}

std::string openmp_wait_policy() {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  std::string out;
  if (policy)
    out = std::string("OMP_WAIT_POLICY=") + policy;
  if (spin)
    out += (out.empty() ? "" : ", ") + std::string("GOMP_SPINCOUNT=") + spin;
  if (out.empty())
    return "libgomp's default (spin about 300,000 times, then sleep)";
  return out +
         (std::getenv(set_by_mpslab) && !policy ? " (set by mpslab)" : " (from the environment)");
}

} // namespace mpslab
