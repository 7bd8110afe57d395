// How a soil particle on the free surface (a dry or partly wetted grain: area test below its
// reference) bounds its fluid neighbours (docs/method.md sections 3.5 and 5; Toyota & Kobayashi are
// silent, the choice is made here after the front-impact failures of the seed comparison):
//
//   dirichlet (default): it is a p = 0 node like any surface particle. A fluid particle i running
//   at a grain
//     asks the PPE for a pressure that stops it, but under the p^ gradient its own pressure never
//     acts on itself: grad p_i = sum (p_j - p^_i) ..., with p_g = p^_i = 0 the grain's pair gives
//     nothing. So i keeps its speed while the grain is pushed by (p_i - p^_g) every step: momentum
//     is created (measured in the seed case: a front particle at 1.7 m/s, p_i = 0.13-0.5 MPa, the
//     first grain kicked to 1.6 m/s in 3 ms, the pile's bottom row a Newton's cradle).
//   solid_face: the grain is a moving solid wall for its fluid neighbours. The pair is
//     left out of the fluid row of the PPE (no-flux, dp/dn = 0 across the face, as for a wall that
//     carries the fluid's pressure); in the fluid particle's gradient the grain carries the fluid
//     particle's own pressure (mirror: p_g -> p_i, and p^_i taken without the grain), so the pair
//     term c_ig (p_i - p^_i) pushes i away from the grain; the grain receives the opposite force,
//       F_g = + sum_i V_i c_ig (p_i - p^_i),   V_i = L_i^d,
//     so the pair conserves momentum. The divergence (or density) source of i still holds the
//     grain's velocity, so the face is impermeable and moves with the grain. A soil particle that
//     is not on the surface (submerged) is an ordinary unknown under either policy.
#pragma once

#include <string_view>

namespace mpslab {

struct DirichletSoilBoundary {
  static constexpr std::string_view name = "dirichlet";
  static constexpr std::string_view description =
      "a surface soil particle is a p = 0 node for its fluid neighbours";
  static constexpr bool solid_face = false;
};

struct SolidFaceSoilBoundary {
  static constexpr std::string_view name = "solid_face";
  static constexpr std::string_view description =
      "a surface soil particle is a moving wall for its fluid neighbours: no-flux in the PPE, "
      "mirrored pressure in their gradient, the reaction on the grain";
  static constexpr bool solid_face = true;
};

} // namespace mpslab
