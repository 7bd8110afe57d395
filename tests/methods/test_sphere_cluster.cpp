// The rigid group standing for a sphere of diameter D = 5 l in 3-D (sphere_cluster.hpp): the
// points of the cubic lattice of spacing l within (D - l)/2 = 2 l of the centre are those with
// i^2 + j^2 + k^2 <= 4, 1 + 6 + 12 + 8 + 6 = 33 (the shells of squared radius 0 to 4 hold 1, 6, 12,
// 8 and 6 lattice points). Every member lies inside the sphere and the next shell (|q| = sqrt(5) l)
// would not. Volumes against the sphere's pi/6 D^3 = 65.45 l^3: 33 l^3 as lattice cells (50.4 %),
// 33 pi/6 l^3 = 17.28 l^3 as member spheres (26.4 %). The group's inertia is isotropic (cubic
// symmetry), and a group dropped on the floor comes to rest on a face of its hull.
#include "methods/soil_integrator.hpp"
#include "methods/sphere_cluster.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <tuple>

using namespace mpslab;

namespace {

constexpr double l = 0.005, D = 5 * l;

} // namespace

TEST_CASE("3-D sphere cluster: 33 cubic-lattice members inside a sphere of diameter 5 l",
          "[dem][dem3d][rigid]") {
  const std::vector<Vec<3>> q = sphere_cluster_offsets(D, l);
  REQUIRE(q.size() == 33);
  std::set<std::tuple<long, long, long>> points;
  double largest = 0.0;
  Vec<3> sum = Vec<3>::Zero();
  for (const Vec<3>& p : q) {
    const Vec<3> index = p / l;
    CHECK((index - index.array().round().matrix()).norm() < 1e-12); // on the lattice
    points.emplace(std::lround(index.x()), std::lround(index.y()), std::lround(index.z()));
    largest = std::max(largest, p.norm() + 0.5 * l);
    sum += p;
  }
  CHECK(points.size() == 33);                    // distinct
  CHECK(largest <= 0.5 * D * (1 + 1e-12));       // every member inside the sphere
  CHECK(std::sqrt(5.0) * l + 0.5 * l > 0.5 * D); // the next shell would stick out
  CHECK(sum.norm() < 1e-15);                     // centred
  const double sphere = M_PI / 6.0 * D * D * D;
  const double cells = q.size() * l * l * l, members = q.size() * M_PI / 6.0 * l * l * l;
  WARN("sphere cluster D = 5 l: " << q.size() << " members, volume " << cells / (l * l * l)
                                  << " l^3 as cells (" << 100 * cells / sphere
                                  << " % of the sphere's " << sphere / (l * l * l) << " l^3), "
                                  << members / (l * l * l) << " l^3 as spheres ("
                                  << 100 * members / sphere << " %)");
  CHECK(cells / sphere == Approx(33.0 / 65.44984694978736).epsilon(1e-12));
  CHECK(cells / sphere == Approx(0.504).margin(5e-4));
  CHECK(members / sphere == Approx(0.264).margin(5e-4));

  ParticleCloud<3> cloud;
  add_sphere_cluster(cloud, Vec<3>(0.05, 0.05, 0.05), D, l, 2650.0, 0);
  dem::SoilIntegrator<3> soil(cloud, DemParameters{}, 0.1, 0.1);
  const Vec<3> I = soil.bodies()[0].principal_inertia;
  CHECK(I.maxCoeff() / I.minCoeff() - 1.0 < 1e-12);
}

TEST_CASE("3-D sphere cluster: a group dropped on the floor comes to rest on a face",
          "[dem][dem3d][rigid]") {
  DemParameters params;
  params.soil_wall.normal_stiffness = 1e5;
  params.soil_wall.rolling_friction = 0.1;
  ParticleCloud<3> cloud;
  add_sphere_cluster(cloud, Vec<3>(0.05, 0.03, 0.05), D, l, 2650.0, 0, Vec<3>(0.1, -0.2, 0.05));
  cloud.angular_velocity.assign(cloud.size(), Vec<3>::Zero());
  dem::SoilIntegrator<3> soil(cloud, params, 0.1, 0.1);
  const std::vector<Vec<3>> gravity(cloud.size(), Vec<3>(0.0, -9.81, 0.0));
  for (int step = 0; step < 1000; ++step)
    soil.advance(cloud, gravity, 1e-3);
  const dem::RigidBody<3>& body = soil.bodies()[0];
  // At rest on a face of the members' hull: the centre stands l/2 above the floor plus the face's
  // distance, between the nearest faces (normals of type (1, 1, 0), five members, sqrt(2) l) and
  // the farthest vertex (2 l).
  INFO("centre height " << body.centre.y() / l << " l");
  CHECK(body.centre.y() <= 2.5 * l);
  CHECK(body.centre.y() >= (std::sqrt(2.0) + 0.5) * l * (1 - 1e-3));
  CHECK(body.velocity.norm() < 1e-3);
  CHECK(body.angular_velocity.norm() < 1e-1);
  CHECK(soil.max_relative_overlap() < 0.05);
}
