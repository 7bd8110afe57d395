#include "experiments/src/build_info.hpp"

namespace mpslab {

BuildInfo build_info() {
  return {MPSLAB_VERSION, MPSLAB_GIT_REVISION, MPSLAB_COMPILER, MPSLAB_BUILD_TYPE};
}

} // namespace mpslab
