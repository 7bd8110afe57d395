// The 3-D tangential spring (dem_contacts.hpp): its displacement xi is a vector in the tangent
// plane, turned into the current plane keeping its length when the contact normal turns (Luding
// 2008, eq. 17). Two spheres pressed together slide past each other along y until xi has built up
// (no slip: mu large) and one rolls on the other about y; then the pair is turned by 30 degrees
// about z, which tilts both histories out of the turned tangent plane, and evaluated at rest. The
// contact force must then be -F_n n' + f_t with F_n = k_n delta, f_t in the turned tangent plane
// and |f_t| = k_t |xi| as before the turn; likewise for the rolling angle.
#include "methods/dem_contacts.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mpslab;

namespace {

constexpr double L = 0.025, rho = 2650.0, overlap = 1e-4;

dem::SoilMembers<3> two_spheres(const Vec<3>& normal) {
  dem::SoilMembers<3> soil;
  const Vec<3> a(0.5, 0.5, 0.5);
  for (const Vec<3>& x : {a, Vec<3>(a + (L - overlap) * normal)}) {
    soil.position.push_back(x);
    soil.velocity.push_back(Vec<3>::Zero());
    soil.angular_velocity.push_back(Vec<3>::Zero());
    soil.diameter.push_back(L);
    soil.mass.push_back(rho * L * L * L);
    soil.body.push_back(soil.body.size());
  }
  return soil;
}

} // namespace

TEST_CASE("3-D: the tangential spring and the rolling angle turn with the contact normal",
          "[dem][dem3d][friction]") {
  DemParameters params;
  params.soil_soil.normal_stiffness = 1e6;
  params.soil_soil.friction = 100.0; // no slip
  params.soil_soil.rolling_friction = 100.0;
  params.soil_soil.restitution = 1.0; // no damping: the force at rest is the springs' alone
  const double k_n = params.soil_soil.normal_stiffness, k_t = params.soil_soil.k_t();
  dem::SpringDashpotContacts<3> contacts(params, 1.0, 1.0);
  std::vector<dem::BodyLoad<3>> load;

  dem::SoilMembers<3> soil = two_spheres(Vec<3>::UnitX());
  std::vector<dem::RigidBody<3>> bodies{dem::make_rigid_body(-1, {0}, soil),
                                        dem::make_rigid_body(-1, {1}, soil)};
  contacts.evaluate(soil, bodies, 0.0, load);
  soil.velocity[0] = Vec<3>(0.0, 0.01, 0.0);        // sliding along y
  soil.angular_velocity[0] = Vec<3>(0.0, 0.5, 0.0); // rolling about y
  for (int step = 0; step < 10; ++step)
    contacts.evaluate(soil, bodies, 1e-4, load);
  REQUIRE(contacts.contacts().size() == 1);
  const Vec<3> xi = contacts.contacts()[0].tangential_displacement;
  const Vec<3> theta = contacts.contacts()[0].rolling_angle;
  // 10 steps of 1e-4 s: v_c = v + (R omega) x n = (0, 0.01, -0.5 R) m/s, theta = omega t.
  CHECK(xi.y() == Approx(1e-5).epsilon(1e-9));
  CHECK(xi.z() == Approx(-0.5 * 0.5 * L * 1e-3).epsilon(1e-9));
  CHECK(theta.y() == Approx(5e-4).epsilon(1e-9));

  const double turn = M_PI / 6.0;
  const Vec<3> n = Vec<3>(std::cos(turn), std::sin(turn), 0.0);
  dem::SoilMembers<3> turned = two_spheres(n);
  bodies = {dem::make_rigid_body(-1, {0}, turned), dem::make_rigid_body(-1, {1}, turned)};
  contacts.evaluate(turned, bodies, 1e-4, load);
  REQUIRE(contacts.contacts().size() == 1);
  const dem::DemContact<3>& c = contacts.contacts()[0];
  const Vec<3> force = load[0].force;
  const Vec<3> f_t = force + c.normal_force * n;
  INFO("xi before " << xi.transpose() << ", after " << c.tangential_displacement.transpose());
  CHECK(c.normal_force == Approx(k_n * overlap).epsilon(1e-9));
  CHECK(std::abs(c.tangential_displacement.dot(n)) < 1e-12 * xi.norm());
  CHECK(c.tangential_displacement.norm() == Approx(xi.norm()).epsilon(1e-12));
  CHECK(std::abs(f_t.dot(n)) < 1e-9 * f_t.norm());
  CHECK(f_t.norm() == Approx(k_t * xi.norm()).epsilon(1e-9));
  CHECK(std::abs(c.rolling_angle.dot(n)) < 1e-12 * theta.norm());
  CHECK(c.rolling_angle.norm() == Approx(theta.norm()).epsilon(1e-12));
  CHECK((load[0].force + load[1].force).norm() < 1e-12 * force.norm()); // action = reaction
}
