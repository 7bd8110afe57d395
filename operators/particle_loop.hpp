// The particle loop every operator runs: f(i) for i = 0 .. n-1, parallel over particles with OpenMP
// (static schedule, so results do not depend on timing). Each call of f must write only particle
// i's own output: no atomics, no shared accumulators; the result is then independent of the thread
// count. The particles are dealt to the threads in chunks of particle_chunk, round robin: the dam
// break clouds list their walls and dummy particles before the fluid, and many loops skip them, so
// equal halves of the index range would give one thread most of the fluid (63 % of it in the
// textbook case).
#pragma once

#include <cstddef>
#include <cstdint>

namespace mpslab {

// Particles a thread takes at a time: large enough that neighbouring particles (and their cache
// lines) stay on one thread, small enough that each thread gets a share of every region.
constexpr std::int64_t particle_chunk = 256;

template <class F>
void for_each_particle(std::size_t n, F&& f) {
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static, particle_chunk)
  for (std::int64_t i = 0; i < count; ++i)
    f(static_cast<std::size_t>(i));
}

// The number of i in 0 .. n-1 with pred(i).
template <class Pred>
std::size_t count_particles(std::size_t n, Pred&& pred) {
  const auto count = static_cast<std::int64_t>(n);
  std::int64_t total = 0;
#pragma omp parallel for schedule(static) reduction(+ : total)
  for (std::int64_t i = 0; i < count; ++i)
    total += pred(static_cast<std::size_t>(i)) ? 1 : 0;
  return static_cast<std::size_t>(total);
}

// The smallest i in 0 .. n-1 with pred(i), or n if there is none.
template <class Pred>
std::size_t first_particle(std::size_t n, Pred&& pred) {
  const auto count = static_cast<std::int64_t>(n);
  std::int64_t first = count;
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::int64_t i = 0; i < count; ++i)
    if (i < first && pred(static_cast<std::size_t>(i)))
      first = i;
  return static_cast<std::size_t>(first);
}

} // namespace mpslab
