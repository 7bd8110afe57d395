#include "experiments/src/soil_coupling.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

namespace mpslab {

DemParameters dem_parameters(const DemConfig& c) {
  DemParameters p;
  p.soil_soil.normal_stiffness = c.kn;
  p.soil_soil.tangential_stiffness = c.kt_ratio * c.kn;
  p.soil_soil.restitution = c.restitution;
  p.soil_soil.friction = c.friction;
  p.soil_soil.rolling_friction = c.rolling_friction;
  p.soil_wall.normal_stiffness = c.wall_kn;
  p.soil_wall.tangential_stiffness = c.wall_kt_ratio * c.wall_kn;
  p.soil_wall.restitution = c.wall_restitution;
  p.soil_wall.friction = c.wall_friction;
  p.soil_wall.rolling_friction = c.rolling_friction;
  p.dt_fraction = c.dt_fraction;
  p.max_overlap_fraction = c.max_overlap;
  return p;
}

SoilCoupling::SoilCoupling(const RunConfig& config, ParticleCloud<2>& cloud, RunRecord&,
                           const std::string& folder, bool resume) {
  if (cloud.count(ParticleKind::soil) == 0)
    return;
  integrator_ = std::make_unique<SoilIntegrator>(cloud, dem_parameters(config.dem),
                                                 config.geometry.tank_width);
  if (resume)
    return;
  if (config.soil.settle_time > 0) {
    integrator_->set_time(-config.soil.settle_time);
    integrator_->settle(cloud, Vec<2>(0.0, -config.gravity), config.soil.settle_time);
  }
  integrator_->set_time(0.0);
  integrator_->reset_max_overlap();
  initial_centroid_ = centroid();
  csv_path_ = folder + "/soil.csv";
  csv_.open(csv_path_);
  if (!csv_)
    throw std::invalid_argument(folder + "/soil.csv: cannot write");
  csv_ << "t,id,group,x,y,angle,u,v,omega,hydro_fx,hydro_fy,hydro_torque,contact_fx,contact_fy,"
          "contact_torque\n";
}

void SoilCoupling::save(StateWriter& out) {
  if (!integrator_)
    return;
  csv_.flush();
  integrator_->save(out);
  out.put(initial_centroid_);
  out.put(static_cast<std::uintmax_t>(std::filesystem::file_size(csv_path_)));
}

void SoilCoupling::load(StateReader& in, const std::string& folder) {
  if (!integrator_)
    return;
  integrator_->load(in);
  in.get(initial_centroid_);
  std::uintmax_t bytes = 0;
  in.get(bytes);
  csv_path_ = folder + "/soil.csv";
  std::filesystem::resize_file(csv_path_, bytes);
  csv_.open(csv_path_, std::ios::app);
  if (!csv_)
    throw std::invalid_argument(csv_path_ + ": cannot append");
}

void SoilCoupling::advance(ParticleCloud<2>& cloud, const MpsStep& step, double dt) {
  if (!integrator_)
    return;
  const auto start = std::chrono::steady_clock::now();
  integrator_->advance(cloud, step.hydrodynamic_acceleration(), dt);
  dem_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void SoilCoupling::write_records(double t) {
  if (!integrator_)
    return;
  for (const auto& b : integrator_->body_records())
    csv_ << fmt::format("{:.6g},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:."
                        "6g},{:.6g},{:.6g},{:.6g}\n",
                        t, b.id, b.group, b.x, b.y, b.angle, b.u, b.v, b.omega,
                        b.hydrodynamic_force.x(), b.hydrodynamic_force.y(), b.hydrodynamic_torque,
                        b.contact_force.x(), b.contact_force.y(), b.contact_torque);
}

} // namespace mpslab

namespace mpslab {

Vec<2> SoilCoupling::centroid() const {
  Vec<2> sum = Vec<2>::Zero();
  double mass = 0.0;
  for (const auto& b : integrator_->bodies()) {
    sum += b.mass * b.centre;
    mass += b.mass;
  }
  return mass > 0 ? Vec<2>(sum / mass) : sum;
}

double SoilCoupling::centroid_travel() const {
  return integrator_ ? (centroid() - initial_centroid_).norm() : NAN;
}

} // namespace mpslab
