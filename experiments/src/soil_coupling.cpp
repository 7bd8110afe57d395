#include "experiments/src/soil_coupling.hpp"

#include "experiments/src/hashing.hpp"
#include "experiments/src/output_files.hpp"
#include "experiments/src/run_folder.hpp"

#include <fmt/format.h>

#include <cerrno>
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

double settling_gate(const RunConfig& config, const ParticleCloud<2>& cloud) {
  const double gate = config.geometry.column_width;
  if (!config.particles.file.empty() || !(gate > 0.0))
    return 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::soil &&
        cloud.position[i].x() - 0.5 * cloud.diameter[i] < gate)
      return 0.0;
  return gate;
}

// After the dry settling no soil particle may reach into the water it is released beside: the first
// pressure solve answers such an overlap with an explosion.
void check_clear_of_water(const ParticleCloud<2>& cloud) {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != ParticleKind::soil)
      continue;
    for (std::size_t j = 0; j < cloud.size(); ++j) {
      if (cloud.kind[j] != ParticleKind::fluid)
        continue;
      const double contact = 0.5 * (cloud.diameter[i] + cloud.diameter[j]);
      const double distance = (cloud.position[i] - cloud.position[j]).norm();
      if (distance < (1.0 - 1e-6) * contact)
        throw std::runtime_error(fmt::format(
            "soil.settle_time: after the dry settling soil particle {} at ({:g}, {:g}) m is {:g} "
            "m from fluid particle {}, inside it (contact at {:g} m); place the pile clear of "
            "the water or shorten the settling",
            i, cloud.position[i].x(), cloud.position[i].y(), distance, j, contact));
    }
  }
}

std::unique_ptr<SoilIntegrator> make_soil_integrator(const RunConfig& config,
                                                     const ParticleCloud<2>& cloud) {
  if (cloud.count(ParticleKind::soil) == 0)
    return nullptr;
  auto integrator = std::make_unique<SoilIntegrator>(cloud, dem_parameters(config.dem),
                                                     config.geometry.tank_width);
  integrator->hold_fixed(config.soil.fixed);
  return integrator;
}

SoilCoupling::SoilCoupling(const RunConfig& config, const ParticleCloud<2>& cloud,
                           SoilIntegrator* integrator)
    : integrator_(integrator) {
  if (!integrator_)
    return;
  gravity_ = config.gravity;
  late_from_ = 0.5 * config.time.end;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == ParticleKind::soil)
      displaced_volume_ += cloud.diameter[i] * cloud.diameter[i];
}

bool SoilCoupling::start(const RunConfig& config, ParticleCloud<2>& cloud,
                         const std::string& folder, const volatile std::sig_atomic_t* stop) {
  if (!integrator_)
    return true;
  if (config.soil.settle_time > 0 && !config.soil.fixed) {
    integrator_->set_time(-config.soil.settle_time);
    if (!integrator_->settle(cloud, Vec<2>(0.0, -config.gravity), config.soil.settle_time, stop,
                             settling_gate(config, cloud)))
      return false;
    check_clear_of_water(cloud);
  }
  integrator_->set_time(0.0);
  integrator_->reset_max_overlap();
  initial_centroid_ = centroid();
  csv_path_ = folder + "/soil.csv";
  errno = 0;
  csv_.open(csv_path_);
  check_csv("cannot write");
  const std::string header = "t,id,group,x,y,angle,u,v,omega,hydro_fx,hydro_fy,hydro_torque,"
                             "contact_fx,contact_fy,contact_torque\n";
  csv_ << header;
  csv_hash_ = fnv1a_64(header);
  check_csv("write failed");
  return true;
}

void SoilCoupling::check_csv(const char* what) {
  if (!csv_)
    throw std::runtime_error(write_error(csv_path_, what));
}

void SoilCoupling::save(StateWriter& out) {
  if (!integrator_)
    return;
  csv_.flush();
  check_csv("write failed, the file is incomplete");
  integrator_->save(out);
  out.put(initial_centroid_);
  out.put(late_force_impulse_);
  out.put(late_duration_);
  out.put(block_means_);
  out.put(block_impulse_);
  out.put(block_duration_);
  std::error_code ec;
  const auto size = std::filesystem::file_size(csv_path_, ec);
  if (ec)
    throw std::runtime_error(fmt::format("{}: cannot read its size ({})", csv_path_, ec.message()));
  out.put(static_cast<std::uintmax_t>(size));
  out.put(csv_hash_);
}

void SoilCoupling::load(StateReader& in, const std::string& folder) {
  if (!integrator_)
    return;
  integrator_->load(in);
  in.get(initial_centroid_);
  in.get(late_force_impulse_);
  in.get(late_duration_);
  in.get(block_means_);
  in.get(block_impulse_);
  in.get(block_duration_);
  advanced_ = true;
  in.get(csv_bytes_);
  in.get(csv_hash_);
  csv_path_ = folder + "/soil.csv";
  check_written_prefix(csv_path_, csv_bytes_, csv_hash_, "the soil records");
}

void SoilCoupling::reopen() {
  if (!integrator_)
    return;
  reopen_for_append(csv_path_, csv_bytes_, csv_);
}

void SoilCoupling::close() {
  if (!integrator_ || !csv_.is_open())
    return;
  errno = 0;
  csv_.flush();
  csv_.close();
  check_csv("write failed on close, the file is incomplete");
}

void SoilCoupling::record_step(double soil_time_before, double dt) {
  if (!integrator_)
    return;
  advanced_ = true;
  if (soil_time_before >= late_from_ - 1e-12) {
    const double impulse = water_force().y() * dt;
    late_force_impulse_ += impulse;
    late_duration_ += dt;
    block_impulse_ += impulse;
    block_duration_ += dt;
    if (block_duration_ >= block_length_ - 1e-12) {
      block_means_.push_back(block_impulse_ / block_duration_);
      block_impulse_ = block_duration_ = 0.0;
    }
  }
}

void SoilCoupling::write_records(double t) {
  if (!integrator_)
    return;
  for (const auto& b : integrator_->body_records()) {
    const std::string row =
        fmt::format("{:.6g},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:."
                    "6g},{:.6g},{:.6g},{:.6g}\n",
                    t, b.id, b.group, b.x, b.y, b.angle, b.u, b.v, b.omega,
                    b.hydrodynamic_force.x(), b.hydrodynamic_force.y(), b.hydrodynamic_torque,
                    b.contact_force.x(), b.contact_force.y(), b.contact_torque);
    csv_ << row;
    csv_hash_ = fnv1a_64(row, csv_hash_);
  }
  check_csv("write failed, the file is incomplete");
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

Vec<2> SoilCoupling::water_force() const {
  if (!integrator_ || !advanced_)
    return Vec<2>(NAN, NAN);
  return integrator_->total_hydrodynamic_load().force +
         Vec<2>(0.0, gravity_ * integrator_->total_mass());
}

double SoilCoupling::late_vertical_water_force_stderr() const {
  const std::size_t n = block_means_.size();
  if (n < 2)
    return NAN;
  double mean = 0.0, square = 0.0;
  for (double f : block_means_)
    mean += f / static_cast<double>(n);
  for (double f : block_means_)
    square += (f - mean) * (f - mean);
  return std::sqrt(square / static_cast<double>(n - 1) / static_cast<double>(n));
}

double SoilCoupling::centroid_travel() const {
  return integrator_ ? (centroid() - initial_centroid_).norm() : NAN;
}

} // namespace mpslab
