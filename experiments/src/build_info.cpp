#include "experiments/src/build_info.hpp"

#include "git_revision.hpp" // generated at build time (cmake/git_revision.cmake)

namespace mpslab {

BuildInfo build_info() {
  return {MPSLAB_VERSION, MPSLAB_GIT_REVISION, MPSLAB_COMPILER, MPSLAB_BUILD_TYPE};
}

} // namespace mpslab
