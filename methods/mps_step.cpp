#include "methods/mps_step.hpp"

#include "methods/pore_water_rows.hpp"
#include "methods/soil_solid_face.hpp"
#include "methods/step_phase_tools.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mpslab {
namespace {

// A solid face leaves the fluid-grain pair out of the fluid row only (ppe_system.hpp): one-sided,
// so no row scaling makes that matrix symmetric.
// The density of the water: that of the fluid particles (0 in a cloud without fluid).
template <int D>
double fluid_density(const ParticleCloud<D>& cloud) {
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::fluid)
      return cloud.density[i];
  return 0.0;
}

bool solid_face_of(const MpsSettings& s) {
  return std::visit([](const auto& b) { return b.solid_face; }, s.soil_boundary);
}

MatrixSymmetry symmetry_of(const MpsSettings& s) {
  const bool density_symmetric =
      std::visit([](const auto& d) { return d.symmetric; }, s.ppe_density);
  return ppe_matrix_symmetric(s.operators.radius, s.operators.weight, s.operators.laplacian) &&
                 density_symmetric && !solid_face_of(s)
             ? MatrixSymmetry::symmetric
             : MatrixSymmetry::general;
}

} // namespace

PolicyConflict policy_conflict(const MpsSettings& s) {
  const bool gradient_mirrors =
      std::visit([](const auto& g) { return mirrors_solid_face<std::remove_cvref_t<decltype(g)>>; },
                 s.operators.gradient);
  if (solid_face_of(s) && !gradient_mirrors)
    return {
        "policies.soil_boundary",
        "policies.soil_boundary = 'solid_face' needs a gradient linear in p_j - p^_i (classic or "
        "directional); the CMPS gradient also reads p^_j and the corrected ones C_i: choose "
        "soil_boundary = 'dirichlet'"};
  for (const auto& info : linear_solver_list()) {
    if (info.name != s.solver.name)
      continue;
    if (solid_face_of(s) && (info.needs_symmetric || info.needs_symmetrisable))
      return {
          "policies.soil_boundary",
          fmt::format("policies.soil_boundary = 'solid_face' makes the PPE matrix non-symmetric "
                      "(a face is left out of its fluid rows only), which no row scaling "
                      "repairs; solver.name = '{}' needs {} matrix: choose a general solver, "
                      "e.g. eigen_bicgstab_ilut",
                      info.name, info.needs_symmetric ? "a symmetric" : "a symmetrisable")};
    if (info.needs_symmetric && symmetry_of(s) == MatrixSymmetry::general)
      return {"solver.name",
              fmt::format("solver.name = '{}' needs a symmetric PPE matrix, and these policies "
                          "assemble a general one (symmetric only with the uniform radius, no "
                          "weight scaling, the classic Laplacian and the pair-average density): "
                          "choose a general solver (eigen_bicgstab_ilut, umfpack, petsc) or, for a "
                          "row-scaled symmetric EMPS matrix, pcg_symmetrised_mic",
                          info.name)};
  }
  return {};
}

template <int D>
MpsStep<D>::MpsStep(const MpsSettings& settings, const ParticleCloud<D>& cloud)
    : settings_(settings), symmetry_(symmetry_of(settings)),
      pore_pressure_(std::visit([](const auto& p) { return p.pore; }, settings.soil_pressure)),
      head_form_(std::visit([](const auto& p) { return p.head_form; }, settings.soil_pressure)),
      pore_water_density_(fluid_density(cloud)),
      solid_face_(solid_face_of(settings) &&
                  std::any_of(cloud.kind.begin(), cloud.kind.end(),
                              [](ParticleKind k) { return k == ParticleKind::soil; })),
      solver_(make_linear_solver(settings.solver)) {
  settings_.operators.neighbours.skin =
      settings_.neighbour_skin * settings_.operators.neighbours.l0;
  NeighbourParams exact = settings_.operators.neighbours;
  exact.skin = 0.0;
  if (const PolicyConflict conflict = policy_conflict(settings_); !conflict.key.empty())
    throw std::invalid_argument(conflict.message);
  ref_ = reference_values<D>(settings_.operators.radius, settings_.operators.weight, cloud, exact);
  // A particle that sees nothing on its reference arrangement has no operators (its n0 divides):
  // a grain much larger than l0 under the uniform radius, whose fluid starts beyond re_n l0.
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] != ParticleKind::dummy && !(ref_.n0[i] > 0.0 && ref_.n0_lap[i] > 0.0))
      throw std::invalid_argument(fmt::format(
          "policies.radius = '{}': {} particle {} of diameter {:g} m has a zero reference number "
          "density (no lattice point of its immersed reference arrangement within re_n or re_lap "
          "times its pair radius); expected radius = 'averaged' for particles this much larger "
          "than l0 = {:g} m",
          std::visit([](const auto& r) { return std::string(r.name); }, settings_.operators.radius),
          to_string(cloud.kind[i]), i, cloud.diameter[i], settings_.operators.neighbours.l0));
}

template <int D>
bool MpsStep<D>::update_neighbours(const ParticleCloud<D>& cloud) {
  // The stored pairs stay complete while no particle moved more than half the skin since the
  // search; a pair beyond its radius has zero weights, and the pairs are in increasing j, so the
  // operators give the same numbers from a refreshed list as from a fresh search.
  const auto& ops = settings_.operators;
  const std::size_t n = cloud.size();
  bool search = list_origin_.size() != n || list_.size() != n;
  if (!search) {
    const double limit = 0.25 * ops.neighbours.skin * ops.neighbours.skin;
    search = first_particle(n, [&](std::size_t i) {
               return (cloud.position[i] - list_origin_[i]).squaredNorm() > limit;
             }) < n;
  }
  if (search) {
    build_neighbour_list<D>(ops.radius, ops.weight, cloud, ops.neighbours, list_);
    list_origin_ = cloud.position;
    return true;
  }
  std::visit(
      [&](const auto& r, const auto& s) {
        refresh_neighbour_list<std::remove_cvref_t<decltype(r)>, std::remove_cvref_t<decltype(s)>>(
            cloud, ops.neighbours, list_);
      },
      ops.radius, ops.weight);
  return false;
}

template <int D>
StepReport MpsStep<D>::advance(ParticleCloud<D>& cloud, double dt, long step, double time) {
  StepReport report;
  const std::size_t n = cloud.size();
  u_start_ = cloud.velocity;
  r_start_ = cloud.position;
  {
    Stopwatch watch(times_.neighbours);
    report.neighbour_rebuilt = update_neighbours(cloud);
  }
  shifting_phase(cloud, report);
  if (pore_pressure_) {
    // Soil rows, and wall rows with soil in range, measure their density error against the start
    // of the step (soil_pressure.hpp); under pore_head so do fluid rows with soil in range (marked
    // 2: they keep their own constraint but are not in head form). n_start_ is computed for those
    // rows only.
    Stopwatch watch(times_.assembly);
    n_start_.assign(n, 0.0);
    own_reference_.assign(n, 0);
    for_each_particle(n, [&](std::size_t i) {
      const ParticleKind kind = cloud.kind[i];
      if (kind == ParticleKind::soil ||
          (kind == ParticleKind::wall && soil_in_range(cloud, list_.of(i))))
        own_reference_[i] = 1;
      else if (head_form_ && kind == ParticleKind::fluid && soil_in_range(cloud, list_.of(i)))
        own_reference_[i] = 2;
      if (own_reference_[i])
        n_start_[i] = number_density_of<D>(list_.of(i));
    });
  }
  explicit_phase(cloud, dt);
  {
    Stopwatch watch(times_.collision);
    report.collisions =
        std::visit([&](const auto& c) { return c.apply(cloud, list_, dt); }, settings_.collision);
  }
  {
    Stopwatch watch(times_.neighbours);
    report.neighbour_rebuilt = update_neighbours(cloud) || report.neighbour_rebuilt;
  }
  report.neighbour_pairs = list_.pairs.size();
  pressure_phase(cloud, dt, report, step, time);
  correction_phase(cloud, dt);
  // Soil: keep the hydrodynamic acceleration, hand position and velocity back to the soil
  // integrator.
  a_hydro_.resize(n);
  for_each_particle(n, [&](std::size_t i) {
    a_hydro_[i].setZero();
    if (cloud.kind[i] == ParticleKind::soil) {
      a_hydro_[i] = (cloud.velocity[i] - u_start_[i]) / dt + a_explicit_[i];
      cloud.velocity[i] = u_start_[i];
      cloud.position[i] = r_start_[i];
    }
  });
  check_finite(cloud, step, time);
  report.escaped = remove_escaped(cloud, step, time, report.wall_reflections);
  return report;
}

template <int D>
void MpsStep<D>::detect_surface(const ParticleCloud<D>& cloud) {
  const std::size_t n = cloud.size();
  n_.assign(n, 0.0);
  mpslab::number_density<D>(list_, n_);
  surface_.assign(n, 0);
  std::visit([&](const auto& fs) { detect_free_surface(fs, cloud, list_, ref_, n_, surface_); },
             settings_.operators.free_surface);
  if (head_form_) // pore water is never free surface (soil_pressure.hpp)
    clear_pore_water_surface(cloud, list_, surface_, wet_);
}

template <int D>
void MpsStep<D>::shifting_phase(ParticleCloud<D>& cloud, StepReport& report) {
  std::visit(
      [&](const auto& shifting) {
        if constexpr (std::remove_cvref_t<decltype(shifting)>::active) {
          {
            Stopwatch watch(times_.surface);
            detect_surface(cloud);
          }
          {
            Stopwatch watch(times_.shifting);
            shifting.apply(cloud, list_, ref_, surface_, settings_.operators.neighbours.l0);
          }
          Stopwatch watch(times_.neighbours);
          report.neighbour_rebuilt = update_neighbours(cloud) || report.neighbour_rebuilt;
        }
      },
      settings_.shifting);
}

template <int D>
void MpsStep<D>::explicit_phase(ParticleCloud<D>& cloud, double dt) {
  Stopwatch watch(times_.explicit_step);
  const std::size_t n = cloud.size();
  lap_u_.assign(n, Vec<D>::Zero());
  const double nu_l = settings_.fluid_viscosity, nu_mix = settings_.soil_viscosity;
  auto nu = [&](std::size_t i, std::size_t j) {
    return cloud.kind[i] == ParticleKind::soil || cloud.kind[j] == ParticleKind::soil ? nu_mix
                                                                                      : nu_l;
  };
  std::visit(
      [&](const auto& lap) {
        laplacian<std::remove_cvref_t<decltype(lap)>, D>(lap, cloud, list_, ref_, cloud.velocity,
                                                         lap_u_, nu);
      },
      settings_.operators.laplacian);
  Vec<D> g = Vec<D>::Zero();
  g[1] = -settings_.gravity;
  // Under pore_pressure the soil keeps its DEM velocity in the PPE; its explicit acceleration goes
  // to DEM with the pressure part (soil_pressure.hpp).
  a_explicit_.assign(n, Vec<D>::Zero());
  for_each_particle(n, [&](std::size_t i) {
    if (!takes_acceleration(cloud.kind[i])) {
      cloud.velocity[i].setZero();
      return;
    }
    if (pore_pressure_ && cloud.kind[i] == ParticleKind::soil) {
      a_explicit_[i] = lap_u_[i] + g;
      return;
    }
    cloud.velocity[i] += dt * (lap_u_[i] + g);
    if (moves_with_fluid(cloud.kind[i]))
      cloud.position[i] += dt * cloud.velocity[i];
  });
}

template class MpsStep<2>;
template class MpsStep<3>;

} // namespace mpslab
