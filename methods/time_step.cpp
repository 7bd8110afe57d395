#include "methods/time_step.hpp"

namespace mpslab {
template double next_time_step<2>(const TimeStepSettings&, std::span<const Vec<2>>, double);
template double next_time_step<3>(const TimeStepSettings&, std::span<const Vec<3>>, double);
} // namespace mpslab
