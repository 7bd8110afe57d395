// The MPS step's pressure phases (docs/method.md section 3): free surface, PPE assembly over fluid,
// soil and wall particles with the constraint's source, the solve; then the pressure-gradient
// correction with each particle's own density, and the solid-face soil boundary
// (soil_boundary.hpp).
#include "methods/mps_step.hpp"

#include "methods/pore_water_rows.hpp"
#include "methods/soil_solid_face.hpp"
#include "methods/step_phase_tools.hpp"

#include <fmt/format.h>

namespace mpslab {

template <int D>
void MpsStep<D>::pressure_phase(ParticleCloud<D>& cloud, double dt, StepReport& report, long step,
                                double time) {
  const std::size_t n = cloud.size();
  const auto& ops = settings_.operators;
  {
    Stopwatch watch(times_.surface);
    detect_surface(cloud);
  }
  {
    Stopwatch watch(times_.assembly);
    report.surface += count_particles(
        n, [&](std::size_t i) { return surface_[i] && cloud.kind[i] != ParticleKind::dummy; });
    const bool uses_div =
        std::visit([](const auto& c) { return c.uses_divergence; }, settings_.constraint);
    div_.assign(n, 0.0);
    if (uses_div)
      std::visit([&](const auto& d) { divergence(d, cloud, list_, ref_, cloud.velocity, div_); },
                 ops.divergence);
    lap_coefficient_.assign(n, 0.0);
    std::visit([&](const auto& lap) { laplacian_coefficients(lap, list_, ref_, lap_coefficient_); },
               ops.laplacian);

    // Warm start: the previous pressure of each particle that is an unknown again.
    face_.assign(n, 0);
    if (solid_face_)
      for_each_particle(
          n, [&](std::size_t i) { face_[i] = surface_[i] && cloud.kind[i] == ParticleKind::soil; });
    const bool at_interface =
        std::visit([](const auto& s) { return s.at_interface; }, settings_.surface_pressure);
    number_ppe_unknowns(cloud, list_, surface_, face_, at_interface, system_);
    const std::size_t m = system_.particle_of.size();
    system_.x.setZero(static_cast<Eigen::Index>(m));
    if (settings_.warm_start)
      for_each_particle(m, [&](std::size_t row) {
        system_.x[static_cast<Eigen::Index>(row)] = cloud.pressure[system_.particle_of[row]];
      });
    system_.symmetry = symmetry_;
    std::visit(
        [&](const auto& constraint, const auto& density, const auto& lap) {
          auto source = [&](std::size_t i, bool at_reference) {
            const bool own = pore_pressure_ && own_reference_[i];
            const double n0 = own ? n_start_[i] : ref_.n0[i];
            return constraint.source(dt, at_reference ? n0 : n_[i], n0, div_[i]);
          };
          // Under pore_head soil enters the PPE at the pore water's density (soil_pressure.hpp).
          std::span<const double> rho = cloud.density;
          if (head_form_ && pore_water_density_ > 0.0) {
            ppe_density_.assign(cloud.density.begin(), cloud.density.end());
            for_each_particle(n, [&](std::size_t i) {
              if (cloud.kind[i] == ParticleKind::soil)
                ppe_density_[i] = pore_water_density_;
            });
            rho = ppe_density_;
          }
          auto factor = [&](std::size_t i, std::size_t j) { return density.factor(rho, i, j); };
          auto weight = [&](const NeighbourPair<D>& pair) { return lap.pair_weight(pair); };
          assemble_ppe(cloud, list_, lap_coefficient_, weight, constraint.diagonal(dt), source,
                       factor, face_,
                       at_interface ? std::span<const char>(surface_) : std::span<const char>(),
                       system_);
          if (head_form_) {
            auto in_head_form = [&](std::size_t i) { return own_reference_[i] == 1 && wet_[i]; };
            add_piezometric_head(cloud, list_, face_, in_head_form,
                                 pore_water_density_ * settings_.gravity, weight, factor, system_);
          }
        },
        settings_.constraint, settings_.ppe_density, ops.laplacian);
    report.unknowns = m;
  }
  {
    Stopwatch watch(times_.solve);
    if (report.unknowns > 0) {
      solver_->compute(system_.A, system_.symmetry, system_.lattice_order);
      report.solve = solver_->solve(system_.b, system_.x);
    } else {
      report.solve = {0, 0.0, true};
    }
  }
  if (!report.solve.converged && settings_.stop_on_solver_failure)
    throw StepFault(fmt::format(
        "step {} t = {:.6g} s: pressure solve did not converge ({} iterations, relative "
        "residual {:.3g}, {} unknowns, solver {})",
        step, time, report.solve.iterations, report.solve.relative_residual, report.unknowns,
        solver_->name()));
  const bool clamp = std::visit([](const auto& p) { return p.clamp; }, settings_.negative_pressure);
  for_each_particle(n, [&](std::size_t i) {
    const int row = system_.row_of[i];
    double p = row >= 0 ? system_.x[row] : 0.0;
    if (clamp && p < 0.0)
      p = 0.0;
    cloud.pressure[i] = p;
  });
}

template <int D>
void MpsStep<D>::correction_phase(ParticleCloud<D>& cloud, double dt) {
  Stopwatch watch(times_.correction);
  const std::size_t n = cloud.size();
  grad_p_.assign(n, Vec<D>::Zero());
  std::visit(
      [&](const auto& g) {
        pressure_gradient(g, cloud, list_, ref_, cloud.pressure, grad_p_);
        using G = std::remove_cvref_t<decltype(g)>;
        if constexpr (mirrors_solid_face<G>)
          if (solid_face_)
            apply_solid_face(g, cloud, list_, ref_, face_, cloud.pressure, grad_p_);
      },
      settings_.operators.gradient);
  for_each_particle(n, [&](std::size_t i) {
    if (!takes_acceleration(cloud.kind[i]))
      return;
    const Vec<D> du = -(dt / cloud.density[i]) * grad_p_[i];
    cloud.velocity[i] += du;
    if (moves_with_fluid(cloud.kind[i]))
      cloud.position[i] += dt * du;
  });
}

template class MpsStep<2>;
template class MpsStep<3>;

} // namespace mpslab
