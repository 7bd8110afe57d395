// The 3-D soil integrator's checkpoint (soil_integrator.hpp, save/load): a sphere-cluster group
// and four spheres with friction and rolling resistance, mid-collision with each other and the
// floor, saved, then run on; an integrator loaded from the saved state takes exactly the same
// steps, bit for bit.
#include "methods/soil_integrator.hpp"
#include "methods/sphere_cluster.hpp"

#include <catch2/catch.hpp>

using namespace mpslab;

TEST_CASE("3-D: the integrator resumes from its checkpoint bit for bit", "[dem][dem3d]") {
  DemParameters params;
  params.soil_soil.normal_stiffness = params.soil_wall.normal_stiffness = 1e5;
  params.soil_soil.rolling_friction = 0.1;
  ParticleCloud<3> cloud;
  add_sphere_cluster(cloud, Vec<3>(0.1, 0.02, 0.1), 0.025, 0.005, 2650.0, 0,
                     Vec<3>(0.2, -0.1, 0.0));
  for (int k = 0; k < 4; ++k)
    cloud.add(ParticleKind::soil, 0.01, 2650.0, Vec<3>(0.13 + 0.011 * k, 0.006, 0.1 + 0.002 * k),
              Vec<3>(-0.1, 0.0, 0.05));
  const ParticleCloud<3> initial = cloud;
  dem::SoilIntegrator<3> soil(cloud, params, 0.3, 0.2);
  const std::vector<Vec<3>> g(cloud.size(), Vec<3>(0.0, -9.81, 0.0));
  for (int step = 0; step < 100; ++step)
    soil.advance(cloud, g, 1e-3);
  REQUIRE(soil.contacts_started() > 0);
  REQUIRE(soil.contact_count() > 0);
  StateWriter out;
  soil.save(out);
  const ParticleCloud<3> saved = cloud;
  for (int step = 0; step < 100; ++step)
    soil.advance(cloud, g, 1e-3);
  ParticleCloud<3> resumed_cloud = initial;
  dem::SoilIntegrator<3> resumed(resumed_cloud, params, 0.3, 0.2);
  resumed_cloud = saved;
  StateReader in(out.bytes());
  resumed.load(in);
  CHECK(in.done());
  for (int step = 0; step < 100; ++step)
    resumed.advance(resumed_cloud, g, 1e-3);
  CHECK(resumed.substeps() == soil.substeps());
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    CHECK(resumed_cloud.position[k] == cloud.position[k]);
    CHECK(resumed_cloud.velocity[k] == cloud.velocity[k]);
    CHECK(resumed_cloud.angular_velocity[k] == cloud.angular_velocity[k]);
  }
  CHECK(resumed.bodies()[0].orientation.coeffs() == soil.bodies()[0].orientation.coeffs());
}
