// Explicit instantiations of the neighbour-list builder for every radius x weight-scaling pair, 2D
// and 3D, so callers compile the pair search once.
#include "operators/neighbour_list.hpp"

#include "operators/averaged_radius.hpp"
#include "operators/length_ratio_weight.hpp"
#include "operators/no_weight_scaling.hpp"
#include "operators/uniform_radius.hpp"
#include "operators/volume_ratio_weight.hpp"

namespace mpslab {

#define MPSLAB_INSTANTIATE(R, S, D)                                                                \
  template void build_neighbour_list<R, S, D>(const ParticleCloud<D>&, const NeighbourParams&,     \
                                              NeighbourList<D>&);                                  \
  template void refresh_neighbour_list<R, S, D>(const ParticleCloud<D>&, const NeighbourParams&,   \
                                                NeighbourList<D>&);
MPSLAB_INSTANTIATE(UniformRadius, NoWeightScaling, 2)
MPSLAB_INSTANTIATE(UniformRadius, LengthRatioWeight, 2)
MPSLAB_INSTANTIATE(UniformRadius, VolumeRatioWeight, 2)
MPSLAB_INSTANTIATE(AveragedRadius, NoWeightScaling, 2)
MPSLAB_INSTANTIATE(AveragedRadius, LengthRatioWeight, 2)
MPSLAB_INSTANTIATE(AveragedRadius, VolumeRatioWeight, 2)
MPSLAB_INSTANTIATE(UniformRadius, NoWeightScaling, 3)
MPSLAB_INSTANTIATE(UniformRadius, LengthRatioWeight, 3)
MPSLAB_INSTANTIATE(UniformRadius, VolumeRatioWeight, 3)
MPSLAB_INSTANTIATE(AveragedRadius, NoWeightScaling, 3)
MPSLAB_INSTANTIATE(AveragedRadius, LengthRatioWeight, 3)
MPSLAB_INSTANTIATE(AveragedRadius, VolumeRatioWeight, 3)
#undef MPSLAB_INSTANTIATE

} // namespace mpslab
