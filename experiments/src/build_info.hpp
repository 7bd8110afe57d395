// What built this binary: version, git revision, compiler, build type (recorded in every
// summary.json).
#pragma once

#include <string>

namespace mpslab {

struct BuildInfo {
  std::string version;
  std::string git_revision;
  std::string compiler;
  std::string build_type;
};

BuildInfo build_info();

} // namespace mpslab
