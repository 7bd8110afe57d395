// The Laplacian operator, one template on its own Laplacian policy (classic_laplacian.hpp,
// instantaneous_laplacian.hpp, inverse_square_laplacian.hpp). Every policy gives a row coefficient
// c_i and a pair weight a_ij (the stored w_lap_ij, or w_lap_ij / r_ij^2) so that
//   lap phi_i = c_i sum_j a_ij (phi_j - phi_i);
// the pressure Poisson assembly builds its matrix from c_i and a_ij (laplacian_coefficients),
// the explicit step applies laplacian() to scalar or vector fields.
// pair_factor(i, j) multiplies each pair term, e.g. a pair viscosity nu_ij or a pair density
// coefficient 2 / (rho_i + rho_j).
#pragma once

#include "operators/neighbour_list.hpp"
#include "operators/particle_cloud.hpp"
#include "operators/particle_loop.hpp"
#include "operators/reference_values.hpp"

#include <concepts>
#include <span>
#include <string_view>
#include <type_traits>

namespace mpslab {

// A Laplacian policy: a name, a description and the row coefficient c_i.
template <class P, int D>
concept LaplacianPolicyFor = requires(const P& policy, std::size_t i, NeighbourRange<D> pairs,
                                      const ReferenceValues& ref) {
  { P::name } -> std::convertible_to<std::string_view>;
  { P::description } -> std::convertible_to<std::string_view>;
  { policy.template coefficient<D>(i, pairs, ref) } -> std::convertible_to<double>;
  { policy.template pair_weight<D>(NeighbourPair<D>{}) } -> std::convertible_to<double>;
};

struct UnitPairFactor {
  double operator()(std::size_t /*i*/, std::size_t /*j*/) const { return 1.0; }
};

template <class Laplacian, int D>
requires LaplacianPolicyFor<Laplacian, D>
void laplacian_coefficients(const Laplacian& policy, const NeighbourList<D>& list,
                            const ReferenceValues& ref, std::type_identity_t<std::span<double>> c) {
  for_each_particle(list.size(), [&](std::size_t i) {
    c[i] = policy.template coefficient<D>(i, list.of(i), ref);
  });
}

// lap phi_i for a scalar field (pressure) or a vector field (velocity, viscosity): Field = double
// or Vec<D>.
template <class Laplacian, int D, class Field, class PairFactor>
requires LaplacianPolicyFor<Laplacian, D>
void laplacian_of_field(const Laplacian& policy, const NeighbourList<D>& list,
                        const ReferenceValues& ref, std::span<const Field> phi,
                        std::span<Field> lap, const PairFactor& pair_factor) {
  for_each_particle(list.size(), [&](std::size_t i) {
    const auto pairs = list.of(i);
    Field sum;
    if constexpr (std::is_arithmetic_v<Field>)
      sum = 0.0;
    else
      sum = Field::Zero();
    for (const auto& pair : pairs)
      sum +=
          (policy.template pair_weight<D>(pair) * pair_factor(i, pair.j)) * (phi[pair.j] - phi[i]);
    lap[i] = policy.template coefficient<D>(i, pairs, ref) * sum;
  });
}

template <class Laplacian, int D, class PairFactor = UnitPairFactor>
requires LaplacianPolicyFor<Laplacian, D>
void laplacian(const Laplacian& policy, const ParticleCloud<D>& /*cloud*/,
               const NeighbourList<D>& list, const ReferenceValues& ref,
               std::type_identity_t<std::span<const double>> phi,
               std::type_identity_t<std::span<double>> lap, const PairFactor& pair_factor = {}) {
  laplacian_of_field<Laplacian, D, double>(policy, list, ref, phi, lap, pair_factor);
}

template <class Laplacian, int D, class PairFactor = UnitPairFactor>
requires LaplacianPolicyFor<Laplacian, D>
void laplacian(const Laplacian& policy, const ParticleCloud<D>& /*cloud*/,
               const NeighbourList<D>& list, const ReferenceValues& ref,
               std::type_identity_t<std::span<const Vec<D>>> u,
               std::type_identity_t<std::span<Vec<D>>> lap, const PairFactor& pair_factor = {}) {
  laplacian_of_field<Laplacian, D, Vec<D>>(policy, list, ref, u, lap, pair_factor);
}

} // namespace mpslab
