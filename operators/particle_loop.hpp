// The particle loop every operator runs: f(i) for i = 0 .. n-1, parallel over particles with OpenMP
// (static schedule, so results do not depend on timing). Each call of f must write only particle
// i's own output: no atomics, no shared accumulators; the result is then independent of the thread
// count.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mpslab {

template <class F>
void for_each_particle(std::size_t n, F&& f) {
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i)
    f(static_cast<std::size_t>(i));
}

} // namespace mpslab
