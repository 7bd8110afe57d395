// Checks made before a DEM run starts (docs/architecture.md, "Reliability design"); each throws
// std::invalid_argument naming the offending parameter, particle or body:
//   - parameters: k_n > 0, k_t >= 0, e in (0, 1], mu >= 0, mu_r >= 0, 0 < dt_fraction <=
//   max_dt_fraction,
//     max_overlap_fraction > 0, tank width W > 0 (and depth > 0 in 3-D: SoilIntegrator);
//   - soil: positive diameter and density, finite state, a group id only on soil particles, no
//   group of one
//     member, no body wider than the tank (or deeper, in 3-D), no overlap at start beyond
//     initial_overlap_tolerance (pairs of different bodies, and members with the walls);
//   - the step resolves the contact: the damping may not reverse the approach speed within one
//   step,
//     2 zeta sqrt(k/m*) dt_dem < 1 (fails for e below about 0.02 at dt_fraction = 1/20).
#pragma once

#include "methods/dem_parameters.hpp"
#include "methods/dem_soil_members.hpp"
#include "methods/rigid_groups.hpp"

#include <cstddef>
#include <span>

namespace mpslab {

void validate_dem_parameters(const DemParameters& params, double tank_width);

namespace dem {

// cloud_index maps a member's local index to its index in the particle cloud (for the messages).
// depth: the tank's extent in z (3-D only).
template <int D>
void validate_initial_soil(const SoilMembers<D>& soil, std::span<const RigidBody<D>> bodies,
                           std::span<const std::size_t> cloud_index, const DemParameters& params,
                           double tank_width, double depth = 0.0);

// t_c = pi / omega of the stiffest contact the bodies can make: omega = sqrt(k / m_a) of the normal
// (k_n) and the tangential (k_t) spring, m_a the apparent mass at the contact point
// (rigid_groups.hpp, contact_masses: a member contact acts on its whole group through its lever
// arm), for the two lightest bodies with each other (if there are two) and the lightest with a
// wall. The DEM step is dt_fraction t_c (1/20 by default): velocity Verlet is stable up to omega dt
// = 2, i.e. dt = 0.64 t_c, so the default keeps a factor 12.7 below the limit of one contact, room
// for a body pressed by several contacts at once. Infinite without bodies.
template <int D>
double stiffest_contact_duration(std::span<const RigidBody<D>> bodies, const SoilMembers<D>& soil,
                                 const DemParameters& params);

// Throws if the damping of either contact law is too strong to be resolved with step dt.
template <int D>
void validate_contact_resolution(std::span<const RigidBody<D>> bodies, const SoilMembers<D>& soil,
                                 const DemParameters& params, double dt);

} // namespace dem

} // namespace mpslab
