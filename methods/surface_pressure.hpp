// Where the PPE puts the free-surface condition p = 0 (docs/method.md section 3).
//
//   particle (default, Koshizuka & Oka 1996): p_i = 0 on every surface particle; the surface
//     particle is not an unknown. The water's surface lies half a diameter above the top particles'
//     centres (the hydrostatic experiment's H_eff), so this puts p = 0 half a spacing too low: a
//     still tank reads rho g L/2 low everywhere (-1.3 % at the hydrostatic probe, l0 = 5 mm).
//   interface: p = 0 half a diameter d_i = L_i / 2 outside the surface particle, along its outward
//     normal, imposed through ghost values as in the symmetric ghost-fluid discretisation of
//     Gibou, Fedkiw, Cheng & Kang (2002, "A second-order-accurate symmetric discretization of the
//     Poisson equation on irregular domains", JCP 176:205-227). The surface particle i is an
//     unknown. Its missing neighbours are taken as ghosts g whose pressure is extrapolated
//     linearly through the interface, p_g = p_i (1 - n.r_ig / d_i). For a full neighbourhood the
//     pair weights a_ij f_ij have a zero first moment, so the missing ones carry
//       sum_g a_ig f_ig r_ig = -sum_j a_ij f_ij r_ij   (j the real, counted neighbours),
//     and with n the outward normal (opposite to that real moment) the ghosts add to the
//     Laplacian sum
//       sum_g a_ig f_ig (p_g - p_i) = -(p_i / d_i) n . sum_g a_ig f_ig r_ig = -p_i m_i / d_i,
//       m_i = | sum_j a_ij f_ij r_ij |.
//     Row i is the constraint's row with that ghost term, its source taken at n_i = n0_i:
//       c_i [sum_j a_ij f_ij (p_j - p_i) - p_i m_i / d_i] = s_i(n0_i, div u*_i),
//     i.e. A_ii = sum_j a_ij f_ij + m_i / d_i, no alpha term. The velocity-divergence part of the
//     source (divergence, mixed) keeps the surface particle incompressible; the number-density
//     part is dropped there because n_i < n0_i at the surface for want of neighbours, not by
//     compression (the density source then gives b_i = 0: the row is the boundary condition
//     alone). Only the diagonal changes, so a symmetric matrix stays symmetric, and m_i > 0 keeps
//     it positive definite. The row holds exactly for a pressure linear along n that is zero at
//     the interface, with u* uniform (a still tank, test_surface_pressure.cpp). The ghost idea is
//     Gibou et al.'s; the first-moment closure of the missing neighbours (no normal is needed,
//     only |moment|) and the source at n0 are this code's choices.
// A surface particle that is a solid face (soil_boundary.hpp) stays out of the PPE under both.
//
// Measured (experiments/hydrostatic/README.md): the still tank at l0 = 5 mm with the mixed
// source, the corrected p^ gradient and the inverse-square Laplacian reads +0.1 % / std 0.9 % at
// the probe (-1.2 % / 0.8 % under `particle`). With the density source it is harmful (the tank
// boils harder; the a/40 dam break's front error 42 % against 30 % under `particle`, dt_max
// 2.5e-4): its surface rows keep no source.
#pragma once

#include <string_view>

namespace mpslab {

struct ParticleSurfacePressure {
  static constexpr std::string_view name = "particle";
  static constexpr std::string_view description =
      "p = 0 on each free-surface particle (Koshizuka & Oka 1996)";
  static constexpr bool at_interface = false;
};

struct InterfaceSurfacePressure {
  static constexpr std::string_view name = "interface";
  static constexpr std::string_view description =
      "p = 0 half a diameter outside each surface particle, by ghost extrapolation (Gibou et al. "
      "2002)";
  static constexpr bool at_interface = true;
};

} // namespace mpslab
