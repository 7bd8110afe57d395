// The divergence operator: one template on its own divergence policy (classic_divergence.hpp,
// directional_divergence.hpp), a particle loop over the stored pairs (weights at re_n).
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/particle_loop.hpp"
#include "operators/reference_values.hpp"

#include <span>
#include <type_traits>

namespace mpslab {

template <class Divergence, int D>
void divergence(const Divergence& policy, const ParticleCloud<D>& /*cloud*/,
                const NeighbourList<D>& list, const ReferenceValues& ref,
                std::type_identity_t<std::span<const Vec<D>>> u,
                std::type_identity_t<std::span<double>> div) {
  for_each_particle(list.size(),
                    [&](std::size_t i) { div[i] = policy.template at<D>(i, list.of(i), u, ref); });
}

} // namespace mpslab
