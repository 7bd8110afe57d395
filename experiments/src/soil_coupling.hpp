// The MPS-DEM coupling of a run (seed eqs. 1-2; method.md sections 3.5, 4-6): the MPS step hands
// each soil particle its hydrodynamic acceleration, the soil integrator (DEM contacts + rigid
// groups) alone moves the soil. Before the release the dry pile settles with DEM alone; per-body
// records go to soil.csv.
#pragma once

#include "experiments/src/config.hpp"
#include "methods/mps_step.hpp"
#include "methods/soil_integrator.hpp"

#include <fstream>
#include <memory>
#include <optional>

namespace mpslab {

class RunRecord;

DemParameters dem_parameters(const DemConfig& config);

class SoilCoupling {
public:
  // No soil particles: inactive. Otherwise validates (std::invalid_argument), settles, opens
  // soil.csv in folder. resume: a checkpoint will be loaded, so neither settle nor start soil.csv
  // afresh.
  SoilCoupling(const RunConfig& config, ParticleCloud<2>& cloud, RunRecord& record,
               const std::string& folder, bool resume = false);
  void save(StateWriter& out);
  void load(StateReader& in, const std::string& folder);

  bool active() const { return integrator_ != nullptr; }
  void advance(ParticleCloud<2>& cloud, const MpsStep& step, double dt);
  void write_records(double t);
  double kinetic_energy() const { return integrator_ ? integrator_->kinetic_energy() : NAN; }
  const SoilIntegrator* integrator() const { return integrator_.get(); }
  double dem_seconds() const { return dem_seconds_; }
  // Distance between the soil's mass centroid now and at the release (after settling), m.
  double centroid_travel() const;

private:
  std::unique_ptr<SoilIntegrator> integrator_;
  std::ofstream csv_;
  std::string csv_path_;
  double dem_seconds_ = 0.0;
  Vec<2> initial_centroid_ = Vec<2>::Zero();
  Vec<2> centroid() const;
};

} // namespace mpslab
