// Checks that involve more than one key (a column larger than the tank, a pile that does not fit,
// ...). fail(key, message) reports the key to blame; it does not return.
#pragma once

#include "experiments/src/config.hpp"

#include <functional>
#include <string>

namespace mpslab {

using ConfigFailure = std::function<void(const std::string& key, const std::string& message)>;

void validate_config(const RunConfig& config, const ConfigFailure& fail);

} // namespace mpslab
