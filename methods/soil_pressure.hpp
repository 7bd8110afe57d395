// How soil particles enter the pressure Poisson equation (docs/method.md sections 3.5 and 5; a
// choice Toyota & Kobayashi leave open, made here after the dry-pile failures of the seed
// comparison):
//
//   pore_pressure (default): the PPE carries the pore-water pressure only; the soil skeleton's
//     weight and its contact (effective) stresses belong to DEM. A soil particle's velocity in the
//     PPE source is its DEM velocity u^n (gravity is not added in the prediction), and the density
//     error of a soil row, and of a wall row with soil within its radius, is measured against its
//     own number density at the start of the step,
//       s_i = -(gamma / dt^2) (n*_i - n^n_i) / n^n_i,
//     so only the fluid's motion around a grain is a source, not how grains happen to be packed
//     (on each other or on the floor). Fluid rows keep the reference n0.
//     The hydrodynamic acceleration handed to DEM is g + nu_mix lap u - grad p / rho_s.
//   pore_head: pore_pressure, with the pore water written as the water it is. Pore-water rows
//     (fluid with soil in range; soil, and walls with soil in range, that are wet: fluid within
//     the Laplacian radius) are never free surface; rows touching soil measure their density
//     error against their start-of-step n (packing is no source); soil
//     enters the PPE with the pore water's density rho_w; and the wet soil rows and walls under
//     soil state their equation in the piezometric head h = p + rho_w g y (Darcy: in a still bed
//     the pore pressure is hydrostatic, div q = 0 with q ~ -grad h, and an impermeable floor has
//     dh/dn = 0), i.e. row i gains sum_j a_ij rho_w g (y_j - y_i) on its right-hand side, so that
//     the hydrostatic pressure satisfies it exactly. Without it a still pile of rigid groups is
//     pushed down by the water (the number-density test flags members and pore fluid inside the
//     pile as surface, and a floor row under soil has no hydrostatic condition). Not the default:
//     in the dam break of the seed comparison (groups in EMPS water) its pressure solve diverges
//     at t = 0.5 s, and around a held 5 cm grain the still water gains energy until the solve
//     fails at 2.4 s (reports/force_fidelity/buoyancy.md).
//   mixture: soil predicted like fluid, u* = u^n + dt (g + nu_mix lap u), density error against
//     the immersed reference n0 (first implementation): the PPE then also tries to hold up a
//     resting pile and to keep grains nested closer than the fluid lattice apart, which
//     duplicates the DEM contact forces (a dry pile is kicked at the release; 22 kPa under the
//     pile in the first step of the seed case).
#pragma once

#include <string_view>

namespace mpslab {

struct PorePressureSoil {
  static constexpr std::string_view name = "pore_pressure";
  static constexpr std::string_view description = "PPE holds pore pressure only: soil at its DEM "
                                                  "velocity, density error vs its start-of-step n";
  static constexpr bool pore = true;
  static constexpr bool head_form = false;
};

struct PoreHeadSoil {
  static constexpr std::string_view name = "pore_head";
  static constexpr std::string_view description =
      "pore_pressure with rows touching soil never surface, soil at the pore water's density, "
      "soil and floor rows in piezometric head";
  static constexpr bool pore = true;
  static constexpr bool head_form = true;
};

struct MixtureSoil {
  static constexpr std::string_view name = "mixture";
  static constexpr std::string_view description =
      "soil predicted with gravity like fluid, density error vs its immersed reference n0";
  static constexpr bool pore = false;
  static constexpr bool head_form = false;
};

} // namespace mpslab
