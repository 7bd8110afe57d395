// Test helper for the DEM impact tests (2-D and 3-D): advances a soil integrator in its own
// sub-steps, with no hydrodynamic force, until a contact has begun and every contact has ended.
#pragma once

#include "operators/particle_cloud.hpp"

#include <catch2/catch.hpp>

#include <vector>

namespace mpslab::test {

template <class Integrator, int D>
void run_through_one_contact(Integrator& soil, ParticleCloud<D>& cloud) {
  const std::vector<Vec<D>> no_force(cloud.size(), Vec<D>::Zero());
  bool touched = false;
  for (int step = 0; step < 10000; ++step) {
    soil.advance(cloud, no_force, soil.dt_dem());
    touched = touched || soil.contact_count() > 0;
    if (touched && soil.contact_count() == 0)
      break;
  }
  REQUIRE(touched);
  REQUIRE(soil.contact_count() == 0);
}

} // namespace mpslab::test
