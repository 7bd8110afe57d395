// From the typed config to the MPS step's settings: policy names become variant alternatives (once,
// at start), with their parameters set from the same [policies] table.
#pragma once

#include "experiments/src/config.hpp"
#include "methods/mps_step.hpp"

namespace mpslab {

MpsSettings mps_settings(const RunConfig& config, double wall_thickness);

} // namespace mpslab
