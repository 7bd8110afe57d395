// Rigid groups of spheres in 3-D (rigid_groups.hpp, rigid_rotation.hpp): the inertia tensor with
// the members' own 2/5 m r^2, the contact masses' bound, a free asymmetric group tumbling without
// load (energy and world angular momentum from the members' velocities, the rotation orthonormal,
// the angular velocity against an independent RK4 integration of Euler's equations), a spinning
// group in gravity falling like a point mass.
#include "methods/soil_integrator.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace mpslab;

namespace {

constexpr double l = 0.005, rho = 2650.0, W = 1.0, depth = 1.0;

// Springs of 1e4 N/m: dt_dem of the 6-member group about 15 us.
DemParameters soft() {
  DemParameters p;
  p.soil_soil.normal_stiffness = p.soil_wall.normal_stiffness = 1e4;
  return p;
}

// Six touching members on the cubic lattice, no two principal moments equal.
ParticleCloud<3> asymmetric_group(const Vec<3>& origin, const Vec<3>& v, const Vec<3>& spin) {
  ParticleCloud<3> cloud;
  for (const Vec<3>& q : {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(2, 0, 0), Vec<3>(0, 1, 0),
                          Vec<3>(0, 1, 1), Vec<3>(2, 0, -1)})
    cloud.add(ParticleKind::soil, l, rho, origin + l * q, v, 0);
  Vec<3> centre = Vec<3>::Zero();
  for (const Vec<3>& x : cloud.position)
    centre += x / static_cast<double>(cloud.size());
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    cloud.velocity[k] = v + spin.cross(cloud.position[k] - centre);
    cloud.angular_velocity[k] = spin;
  }
  return cloud;
}

double member_energy(const ParticleCloud<3>& cloud) {
  double e = 0.0;
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    const double m = cloud.mass(k), sphere = 0.1 * m * l * l;
    e += 0.5 * m * cloud.velocity[k].squaredNorm() +
         0.5 * sphere * cloud.angular_velocity[k].squaredNorm();
  }
  return e;
}

Vec<3> member_angular_momentum(const ParticleCloud<3>& cloud) {
  Vec<3> L = Vec<3>::Zero();
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    const double m = cloud.mass(k);
    L += m * cloud.position[k].cross(cloud.velocity[k]) +
         0.1 * m * l * l * cloud.angular_velocity[k];
  }
  return L;
}

// Euler's equations in the body frame, RK4: dl/dt = l x (l / I), dq/dt = q (0, l / I) / 2.
Vec<3> euler_angular_velocity(Eigen::Quaterniond q, Vec<3> lb, const Vec<3>& I, double t,
                              int steps) {
  const double h = t / steps;
  using State = Eigen::Matrix<double, 7, 1>;
  const auto rate = [&I](const State& s) {
    const Vec<3> lv = s.head<3>(), w = lv.cwiseQuotient(I);
    const Eigen::Quaterniond qs(s[3], s[4], s[5], s[6]);
    const Eigen::Quaterniond dq = qs * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
    State r;
    r.head<3>() = lv.cross(w);
    r.tail<4>() = 0.5 * Eigen::Vector4d(dq.w(), dq.x(), dq.y(), dq.z());
    return r;
  };
  State s;
  s << lb, q.w(), q.x(), q.y(), q.z();
  for (int k = 0; k < steps; ++k) {
    const State k1 = rate(s), k2 = rate(s + 0.5 * h * k1), k3 = rate(s + 0.5 * h * k2),
                k4 = rate(s + h * k3);
    s += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  q = Eigen::Quaterniond(s[3], s[4], s[5], s[6]).normalized();
  lb = s.head<3>();
  return q * Vec<3>(lb.cwiseQuotient(I));
}

} // namespace

TEST_CASE("3-D: the inertia tensor of two touching spheres, and a free sphere's contact masses",
          "[dem][dem3d][rigid]") {
  ParticleCloud<3> cloud;
  cloud.add(ParticleKind::soil, l, rho, Vec<3>(0.5 - 0.5 * l, 0.5, 0.5), Vec<3>::Zero(), 0);
  cloud.add(ParticleKind::soil, l, rho, Vec<3>(0.5 + 0.5 * l, 0.5, 0.5), Vec<3>::Zero(), 0);
  cloud.add(ParticleKind::soil, l, rho, Vec<3>(0.2, 0.2, 0.2));
  dem::SoilIntegrator<3> soil(cloud, DemParameters{}, W, depth);
  const double m = rho * l * l * l;
  // Axial: 2 (2/5) m (l/2)^2 = 0.2 m l^2; across: 2 m (l/2)^2 + 0.2 m l^2 = 0.7 m l^2.
  const dem::RigidBody<3>& pair = soil.bodies()[0];
  CHECK(pair.principal_inertia[0] == Approx(0.2 * m * l * l).epsilon(1e-12));
  CHECK(pair.principal_inertia[1] == Approx(0.7 * m * l * l).epsilon(1e-12));
  CHECK(pair.principal_inertia[2] == Approx(0.7 * m * l * l).epsilon(1e-12));
  CHECK(std::abs(std::abs((pair.orientation * Vec<3>::UnitX()).x()) - 1.0) < 1e-12);
  const dem::RigidBody<3>& grain = soil.bodies()[1];
  for (int a = 0; a < 3; ++a) // the free sphere: 2/5 m (l/2)^2
    CHECK(grain.principal_inertia[a] == Approx(0.1 * m * l * l).epsilon(1e-12));
  dem::SoilMembers<3> one;
  one.position = {Vec<3>(0.2, 0.2, 0.2)};
  one.velocity = {Vec<3>::Zero()};
  one.angular_velocity = {Vec<3>::Zero()};
  one.diameter = {l};
  one.mass = {m};
  one.body = {0};
  const ContactMasses masses = dem::contact_masses(dem::make_rigid_body(-1, {0}, one), one);
  CHECK(masses.normal == Approx(m).epsilon(1e-12));
  CHECK(masses.tangential == Approx(2.0 * m / 7.0).epsilon(1e-12));
}

TEST_CASE("3-D: the contact masses bound the apparent mass at every member, in every direction",
          "[dem][dem3d][rigid]") {
  ParticleCloud<3> cloud = asymmetric_group(Vec<3>(0.5, 0.5, 0.5), Vec<3>::Zero(), Vec<3>::Zero());
  dem::SoilIntegrator<3> soil(cloud, DemParameters{}, W, depth);
  const dem::RigidBody<3>& body = soil.bodies()[0];
  dem::SoilMembers<3> members;
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    members.position.push_back(cloud.position[k]);
    members.velocity.push_back(cloud.velocity[k]);
    members.angular_velocity.push_back(cloud.angular_velocity[k]);
    members.diameter.push_back(l);
    members.mass.push_back(cloud.mass(k));
    members.body.push_back(0);
  }
  const ContactMasses bound = dem::contact_masses(body, members);
  const Eigen::Matrix3d inverse = body.world_inertia().inverse();
  const auto apparent = [&](const Vec<3>& rho_arm, const Vec<3>& t) {
    const Vec<3> a = rho_arm.cross(t);
    return 1.0 / (1.0 / body.mass + a.dot(inverse * a));
  };
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  double tightest_normal = 1e300, tightest_tangential = 1e300;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t k = trial % body.members.size();
    const Vec<3> n = Vec<3>(normal(rng), normal(rng), normal(rng)).normalized();
    Vec<3> t = n.cross(Vec<3>(normal(rng), normal(rng), normal(rng))).normalized();
    const Vec<3> q = body.offset(k);
    tightest_normal = std::min(tightest_normal, apparent(q, n) / bound.normal);
    tightest_tangential =
        std::min(tightest_tangential, apparent(q + 0.5 * l * n, t) / bound.tangential);
  }
  CHECK(tightest_normal >= 1.0);
  CHECK(tightest_tangential >= 1.0);
}

TEST_CASE("3-D: a free asymmetric group tumbles keeping its energy, angular momentum and shape",
          "[dem][dem3d][rigid]") {
  const Vec<3> spin(30.0, 50.0, -40.0);
  ParticleCloud<3> cloud = asymmetric_group(Vec<3>(0.5, 0.5, 0.5), Vec<3>::Zero(), spin);
  dem::SoilIntegrator<3> soil(cloud, soft(), W, depth);
  const dem::RigidBody<3> start = soil.bodies()[0];
  REQUIRE(start.principal_inertia[1] - start.principal_inertia[0] >
          1e-3 * start.principal_inertia[0]);
  REQUIRE(start.principal_inertia[2] - start.principal_inertia[1] >
          1e-3 * start.principal_inertia[1]);
  const double e0 = member_energy(cloud);
  const Vec<3> L0 = member_angular_momentum(cloud);
  const std::vector<Vec<3>> none(cloud.size(), Vec<3>::Zero());
  std::vector<double> distance0;
  for (const Vec<3>& x : cloud.position)
    distance0.push_back((x - start.centre).norm());
  double worst_energy = 0.0, worst_momentum = 0.0, worst_orthonormal = 0.0, worst_shape = 0.0;
  double largest_turn = 0.0;
  const double t_end = 0.5, dt = 1e-3;
  for (int step = 0; step < static_cast<int>(t_end / dt + 0.5); ++step) {
    soil.advance(cloud, none, dt);
    const dem::RigidBody<3>& body = soil.bodies()[0];
    worst_energy = std::max(worst_energy, std::abs(member_energy(cloud) / e0 - 1.0));
    worst_momentum =
        std::max(worst_momentum, (member_angular_momentum(cloud) - L0).norm() / L0.norm());
    const Eigen::Matrix3d R = body.rotation();
    worst_orthonormal = std::max(
        worst_orthonormal, (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff());
    for (std::size_t k = 0; k < cloud.size(); ++k)
      worst_shape = std::max(worst_shape,
                             std::abs((cloud.position[k] - body.centre).norm() - distance0[k]) / l);
    largest_turn = std::max(largest_turn, (body.angular_velocity - spin).norm() / spin.norm());
  }
  const dem::RigidBody<3>& body = soil.bodies()[0];
  const Vec<3> reference = euler_angular_velocity(
      start.orientation, start.orientation.conjugate() * start.angular_momentum,
      start.principal_inertia, t_end, 200000);
  const double omega_error = (body.angular_velocity - reference).norm() / reference.norm();
  WARN("free tumbling group over "
       << soil.substeps() << " sub-steps of " << soil.dt_dem() * 1e6 << " us: energy "
       << worst_energy << ", angular momentum " << worst_momentum << ", R^T R - 1 "
       << worst_orthonormal << ", member distances " << worst_shape << " l; omega against RK4 "
       << omega_error << "; omega turned by up to " << largest_turn << " of |omega_0|");
  CHECK(soil.substeps() > 10000);
  CHECK(largest_turn > 0.1); // it does tumble
  CHECK(worst_energy < 1e-6);
  CHECK(worst_momentum < 1e-6);
  CHECK(worst_orthonormal < 1e-12);
  CHECK(worst_shape < 1e-10);
  CHECK(omega_error < 1e-4);
}

TEST_CASE("3-D: a spinning group in gravity falls exactly like a point mass",
          "[dem][dem3d][rigid]") {
  const Vec<3> x0(0.5, 0.6, 0.5), v0(0.3, 0.5, -0.2), gravity(0.0, -9.81, 0.0);
  ParticleCloud<3> cloud = asymmetric_group(x0, v0, Vec<3>(3.0, -2.0, 5.0));
  dem::SoilIntegrator<3> soil(cloud, soft(), W, depth);
  const Vec<3> c0 = soil.bodies()[0].centre, L0 = soil.bodies()[0].angular_momentum;
  const std::vector<Vec<3>> g(cloud.size(), gravity);
  double t = 0.0;
  for (int step = 0; step < 200; ++step) {
    soil.advance(cloud, g, 1e-3);
    t += 1e-3;
  }
  const dem::RigidBody<3>& body = soil.bodies()[0];
  CHECK(soil.contacts_started() == 0); // the members touch each other, but are one body
  CHECK((body.centre - (c0 + v0 * t + 0.5 * gravity * t * t)).norm() < 1e-12);
  CHECK((body.velocity - (v0 + gravity * t)).norm() < 1e-12);
  CHECK((body.angular_momentum - L0).norm() < 1e-9 * L0.norm()); // uniform gravity: no torque
}
