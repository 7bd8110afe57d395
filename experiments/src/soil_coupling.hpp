// The soil of a run (Toyota & Kobayashi, eqs. 1-2; docs/method.md sections 3.5, 4-6): the soil
// integrator is made here and moved into the Simulation (methods/simulation.hpp), which couples it
// to the MPS step. Before the release the dry pile settles with DEM alone; the soil's records
// (soil.csv, the water's force on it, its travel) are kept here.
#pragma once

#include "experiments/src/config.hpp"
#include "methods/mps_step.hpp"
#include "methods/soil_integrator.hpp"

#include <csignal>
#include <fstream>
#include <memory>
#include <optional>

namespace mpslab {

class RunRecord;

DemParameters dem_parameters(const DemConfig& config);
// The run's soil integrator on `cloud`, or null without soil particles. Validates the soil
// (std::invalid_argument).
std::unique_ptr<SoilIntegrator> make_soil_integrator(const RunConfig& config,
                                                     const ParticleCloud<2>& cloud);
// The dam's gate of the dry settling: x = geometry.column_width when the water column stands at the
// left wall and the whole pile to its right, else 0 (none; SoilIntegrator::settle).
double settling_gate(const RunConfig& config, const ParticleCloud<2>& cloud);
// Throws std::runtime_error naming the pair when a soil particle lies inside a fluid particle
// (closer than half the sum of their diameters), as a pile settled into the water would.
void check_clear_of_water(const ParticleCloud<2>& cloud);

class SoilCoupling {
public:
  // The records of `integrator` (made by make_soil_integrator on `cloud`, owned by the run's
  // Simulation); null: inactive. Touches no file.
  SoilCoupling(const RunConfig& config, const ParticleCloud<2>& cloud, SoilIntegrator* integrator);
  // A new run: settles the dry pile and starts <folder>/soil.csv. Returns false when *stop became
  // set during the settling (the run is then to be stopped, nothing else written).
  bool start(const RunConfig& config, ParticleCloud<2>& cloud, const std::string& folder,
             const volatile std::sig_atomic_t* stop = nullptr);
  void save(StateWriter& out);
  // Reads the state of a checkpoint and checks that <folder>/soil.csv holds what it had written
  // (std::invalid_argument otherwise); touches no file.
  void load(StateReader& in, const std::string& folder);
  // After load: cuts soil.csv back to the checkpoint's length and appends from there.
  void reopen();
  // Flushes and closes soil.csv, checking that every record reached the file.
  void close();

  bool active() const { return integrator_ != nullptr; }
  // After a step of dt that began at the soil integrator's time `soil_time_before`: the water's
  // force of that step enters the late-half statistics.
  void record_step(double soil_time_before, double dt);
  void write_records(double t);
  double kinetic_energy() const { return integrator_ ? integrator_->kinetic_energy() : NAN; }
  const SoilIntegrator* integrator() const { return integrator_; }
  // Distance between the soil's mass centroid now and at the release (after settling), m.
  double centroid_travel() const;
  // The force the water puts on all soil bodies in the last step, sum m_k (a_h,k - g) [N/m]: the
  // hydrodynamic load without the bodies' weight (pressure and viscous terms). NaN without soil
  // and before the first step.
  Vec<2> water_force() const;
  // The water's vertical force averaged over the steps of the last half of the run (t >= end / 2),
  // weighted by their dt [N/m]; NaN before that half.
  double late_vertical_water_force() const {
    return late_duration_ > 0.0 ? late_force_impulse_ / late_duration_ : NAN;
  }
  // The standard error of that mean by batch means: the spread of its 0.05 s block means over the
  // square root of their number (the per-step force is noisy and correlated in time) [N/m]. NaN
  // with fewer than two blocks.
  double late_vertical_water_force_stderr() const;
  // The water the soil displaces, V = sum of its particles' volumes L_k^2 (docs/method.md section
  // 1) [m^2]: L^2 for a grain, 19 l0^2 for a 19-member group.
  double displaced_volume() const { return displaced_volume_; }

private:
  SoilIntegrator* integrator_ = nullptr;
  std::ofstream csv_;
  std::string csv_path_;
  std::uintmax_t csv_bytes_ = 0; // soil.csv's length in the checkpoint being resumed
  std::uint64_t csv_hash_ = 0;   // FNV-1a of what soil.csv holds (hashing.hpp)
  void check_csv(const char* what);
  double displaced_volume_ = 0.0, gravity_ = 0.0;
  bool advanced_ = false; // a step has handed the soil its load
  double late_from_ = 0.0, late_force_impulse_ = 0.0, late_duration_ = 0.0;
  static constexpr double block_length_ = 0.05; // s
  std::vector<double> block_means_;
  double block_impulse_ = 0.0, block_duration_ = 0.0;
  Vec<2> initial_centroid_ = Vec<2>::Zero();
  Vec<2> centroid() const;
};

} // namespace mpslab
