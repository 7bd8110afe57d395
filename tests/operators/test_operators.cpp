// Number density, gradient, divergence and Laplacian, shared per axis over the policy type lists of
// policies.hpp: exactness where it must hold on a full lattice (2D and 3D), gradient of a constant,
// sum_k n_k = n, and EMPS against classic: equal on a perfect lattice, different (by a reported
// amount) on a jittered one.
#include "operator_fixtures.hpp"

#include "operators/policies.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace mpslab;
using namespace mpslab::testing;

namespace {

constexpr double l0 = 0.01;
const NeighbourParams params{2.1, 3.1, l0};

using ClassicLists = Prepared<UniformRadius, NoWeightScaling, 2>;
using EmpsLists = Prepared<AveragedRadius, LengthRatioWeight, 2>;

template <int D>
double test_field(const Vec<D>& x) { // smooth, O(1) over the block
  double f = 1.0;
  for (int k = 0; k < D; ++k)
    f *= std::sin(20.0 * x[k] + 0.3 * k);
  return f;
}

template <class Gradient, int D>
std::vector<Vec<D>> gradient_of(const Gradient& g, const ParticleCloud<D>& cloud,
                                const NeighbourList<D>& list, const ReferenceValues& ref,
                                const std::vector<double>& p) {
  std::vector<Vec<D>> grad(cloud.size());
  pressure_gradient(g, cloud, list, ref, p, grad);
  return grad;
}

} // namespace

TEMPLATE_LIST_TEST_CASE("gradient of a constant is zero everywhere", "[gradient]",
                        policy_types_t<GradientPolicy>) {
  ParticleCloud<2> cloud = square_block<2>(20, l0);
  SECTION("perfect lattice") {}
  SECTION("jittered lattice 0.3 l0") {
    jitter(cloud, 0.3, l0, 11);
  }
  const std::vector<double> p(cloud.size(), 1234.5);
  for (const bool emps : {false, true}) {
    const auto grad = emps ? gradient_of(TestType{}, cloud, EmpsLists(cloud, params).list,
                                         EmpsLists(cloud, params).ref, p)
                           : gradient_of(TestType{}, cloud, ClassicLists(cloud, params).list,
                                         ClassicLists(cloud, params).ref, p);
    double largest = 0.0;
    for (const auto& g : grad)
      largest = std::max(largest, g.norm());
    CHECK(largest == 0.0);
  }
}

TEMPLATE_TEST_CASE("gradient of a linear field is exact on the lattice interior", "[gradient]",
                   ClassicGradient, DirectionalGradient, CorrectedGradient,
                   CorrectedMinimumGradient) {
  const ParticleCloud<2> cloud = square_block<2>(20, l0);
  const Vec<2> slope(3.0e4, -1.5e4);
  std::vector<double> p(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    p[i] = 1.0e3 + slope.dot(cloud.position[i]);
  const ClassicLists lists(cloud, params);
  const auto grad = gradient_of(TestType{}, cloud, lists.list, lists.ref, p);
  // p^ is the neighbourhood minimum: the interior needs the neighbours' neighbours inside too.
  for (std::size_t i : interior<2>(cloud, 20, l0, 2 * 2.1)) {
    CHECK(grad[i].x() == Approx(slope.x()).epsilon(1e-11));
    CHECK(grad[i].y() == Approx(slope.y()).epsilon(1e-11));
  }
}

TEST_CASE("corrected gradient: a linear field is exact on a jittered block, edges included",
          "[gradient]") {
  ParticleCloud<2> cloud = square_block<2>(20, l0);
  jitter(cloud, 0.3, l0, 7);
  const Vec<2> slope(3.0e4, -1.5e4);
  std::vector<double> p(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    p[i] = 1.0e3 + slope.dot(cloud.position[i]);
  const ClassicLists classic_lists(cloud, params);
  const EmpsLists emps_lists(cloud, params);
  for (const bool emps : {false, true}) {
    const auto grad =
        emps ? gradient_of(CorrectedGradient{}, cloud, emps_lists.list, emps_lists.ref, p)
             : gradient_of(CorrectedGradient{}, cloud, classic_lists.list, classic_lists.ref, p);
    double worst = 0.0;
    for (const auto& g : grad)
      worst = std::max(worst, (g - slope).norm() / slope.norm());
    INFO("emps lists " << emps);
    CHECK(worst < 1e-10);
  }
  // The classic gradient on the same arrangement is off by a fraction of the slope.
  const auto classic =
      gradient_of(ClassicGradient{}, cloud, classic_lists.list, classic_lists.ref, p);
  double classic_worst = 0.0;
  for (std::size_t i : interior<2>(cloud, 20, l0, 2 * 2.1))
    classic_worst = std::max(classic_worst, (classic[i] - slope).norm() / slope.norm());
  CHECK(classic_worst > 0.05);
}

TEST_CASE("CMPS gradient: pair terms cancel; its value on a linear field is reported",
          "[gradient]") {
  ParticleCloud<2> cloud = square_block<2>(20, l0);
  jitter(cloud, 0.2, l0, 5);
  const Vec<2> slope(3.0e4, -1.5e4);
  std::vector<double> p(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    p[i] = 1.0e3 + slope.dot(cloud.position[i]);
  const ClassicLists lists(cloud, params);
  const auto grad = gradient_of(CmpsGradient{}, cloud, lists.list, lists.ref, p);
  Vec<2> total = Vec<2>::Zero();
  double scale = 0.0;
  for (const auto& g : grad) {
    total += g;
    scale += g.norm();
  }
  CHECK(total.norm() <=
        1e-12 * scale); // uniform radius, no size weight, one n0: momentum is conserved
  const ParticleCloud<2> lattice = square_block<2>(20, l0);
  for (std::size_t i = 0; i < lattice.size(); ++i)
    p[i] = 1.0e3 + slope.dot(lattice.position[i]);
  const ClassicLists on_lattice(lattice, params);
  const auto grad_lattice =
      gradient_of(CmpsGradient{}, lattice, on_lattice.list, on_lattice.ref, p);
  double largest = 0.0;
  for (std::size_t i : interior<2>(lattice, 20, l0, 2 * 2.1))
    largest = std::max(largest, grad_lattice[i].norm());
  // Reported, not asserted: with p^ the neighbourhood minimum, p - p^ is the same constant at every
  // interior particle of a linear field, so ((p_i + p_j) - (p^_i + p^_j)) is constant and its
  // weighted sum of r_ij vanishes.
  WARN("CMPS gradient of a linear field (|grad p| = "
       << slope.norm() << ") on the lattice interior: largest |grad| = " << largest);
}

TEMPLATE_LIST_TEST_CASE("divergence of a linear field is exact on a full lattice, 2D and 3D",
                        "[divergence]", policy_types_t<DivergencePolicy>) {
  SECTION("2D") {
    const ParticleCloud<2> cloud = square_block<2>(20, l0);
    Eigen::Matrix2d A;
    A << 2.0, -0.7, 0.4, -0.5;
    std::vector<Vec<2>> u(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      u[i] = A * cloud.position[i] + Vec<2>(0.1, 0.2);
    const EmpsLists lists(cloud, params);
    std::vector<double> div(cloud.size());
    divergence(TestType{}, cloud, lists.list, lists.ref, u, div);
    for (std::size_t i : interior<2>(cloud, 20, l0, 2.1))
      CHECK(div[i] == Approx(A.trace()).epsilon(1e-11));
  }
  SECTION("3D") {
    const ParticleCloud<3> cloud = square_block<3>(10, l0);
    Eigen::Matrix3d A;
    A << 2.0, -0.7, 0.4, -0.5, 1.0, 0.3, 0.2, 0.1, 0.6;
    std::vector<Vec<3>> u(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      u[i] = A * cloud.position[i];
    const Prepared<UniformRadius, NoWeightScaling, 3> lists(cloud, params);
    std::vector<double> div(cloud.size());
    divergence(TestType{}, cloud, lists.list, lists.ref, u, div);
    const auto inside = interior<3>(cloud, 10, l0, 2.1);
    REQUIRE(!inside.empty());
    for (std::size_t i : inside)
      CHECK(div[i] == Approx(A.trace()).epsilon(1e-11));
  }
}

TEMPLATE_LIST_TEST_CASE("Laplacian of a quadratic is exact on a full lattice, 2D and 3D",
                        "[laplacian]", policy_types_t<LaplacianPolicy>) {
  SECTION("2D scalar and vector") {
    const ParticleCloud<2> cloud = square_block<2>(24, l0);
    auto phi = [](const Vec<2>& x) {
      return 3.0 * x.x() * x.x() - 2.0 * x.x() * x.y() + 5.0 * x.y() * x.y() + x.x();
    };
    std::vector<double> f(cloud.size()), lap(cloud.size());
    std::vector<Vec<2>> u(cloud.size()), lap_u(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Vec<2>& x = cloud.position[i];
      f[i] = phi(x);
      u[i] = Vec<2>(x.x() * x.x(), x.x() * x.y() - x.y() * x.y());
    }
    const ClassicLists lists(cloud, params);
    laplacian(TestType{}, cloud, lists.list, lists.ref, f, lap);
    laplacian(TestType{}, cloud, lists.list, lists.ref, u, lap_u);
    const auto inside = interior<2>(cloud, 24, l0, 3.1);
    REQUIRE(!inside.empty());
    for (std::size_t i : inside) {
      CHECK(lap[i] == Approx(2.0 * (3.0 + 5.0)).epsilon(1e-10));
      CHECK(lap_u[i].x() == Approx(2.0).epsilon(1e-10));
      CHECK(lap_u[i].y() == Approx(-2.0).epsilon(1e-10));
    }
    // The row coefficient reproduces the operator: lap phi_i = c_i sum_j a_ij (phi_j - phi_i).
    std::vector<double> c(cloud.size());
    laplacian_coefficients(TestType{}, lists.list, lists.ref, c);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      double sum = 0.0;
      for (const auto& pair : lists.list.of(i))
        sum += TestType{}.pair_weight(pair) * (f[pair.j] - f[i]);
      CHECK(c[i] * sum == Approx(lap[i]).epsilon(1e-13));
    }
  }
  SECTION("3D") {
    const ParticleCloud<3> cloud = square_block<3>(12, l0);
    std::vector<double> f(cloud.size()), lap(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      f[i] = cloud.position[i].squaredNorm() + cloud.position[i].z();
    const Prepared<AveragedRadius, VolumeRatioWeight, 3> lists(cloud, params);
    laplacian(TestType{}, cloud, lists.list, lists.ref, f, lap);
    const auto inside = interior<3>(cloud, 12, l0, 3.1);
    REQUIRE(!inside.empty());
    for (std::size_t i : inside)
      CHECK(lap[i] == Approx(6.0).epsilon(1e-10));
  }
}

TEMPLATE_LIST_TEST_CASE("sum over k of n_k equals n, two sizes, jittered", "[number_density]",
                        policy_types_t<WeightPolicy>) {
  ParticleCloud<2> cloud = block_with_grain(24, l0, 5.0);
  jitter(cloud, 0.3, l0, 3);
  const Prepared<AveragedRadius, TestType, 2> lists(cloud, params);
  std::vector<double> n(cloud.size());
  std::vector<Vec<2>> n_k(cloud.size());
  std::vector<int> count(cloud.size());
  number_density(lists.list, n);
  directional_number_density(lists.list, n_k);
  neighbour_count(lists.list, count);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    CHECK(n_k[i].sum() == Approx(n[i]).epsilon(1e-13));
    int within = 0;
    for (const auto& pair : lists.list.of(i))
      within += std::sqrt(pair.r2) <
                AveragedRadius::radius(params.re_n, cloud.diameter[i], cloud.diameter[pair.j], l0);
    CHECK(count[i] == within);
  }
}

namespace {

struct Comparison {
  double n = 0, div = 0, grad = 0,
         lap = 0; // largest |EMPS - classic| / largest |classic|, over the interior
};

// Classic operators on the classic list against the EMPS ones on the EMPS list, all diameters l0.
Comparison compare_emps_with_classic(const ParticleCloud<2>& cloud,
                                     const std::vector<std::size_t>& inside) {
  const ClassicLists classic(cloud, params);
  const EmpsLists emps(cloud, params);
  const std::size_t N = cloud.size();
  std::vector<double> p(N), n_c(N), n_e(N), div_c(N), div_e(N), lap_c(N), lap_e(N);
  std::vector<Vec<2>> u(N), grad_c(N), grad_e(N);
  for (std::size_t i = 0; i < N; ++i) {
    const Vec<2>& x = cloud.position[i];
    p[i] = test_field<2>(x);
    u[i] = Vec<2>(test_field<2>(x), std::cos(15.0 * x.x()) * x.y() * 40.0);
  }
  number_density(classic.list, n_c);
  number_density(emps.list, n_e);
  divergence(ClassicDivergence{}, cloud, classic.list, classic.ref, u, div_c);
  divergence(DirectionalDivergence{}, cloud, emps.list, emps.ref, u, div_e);
  pressure_gradient(ClassicGradient{}, cloud, classic.list, classic.ref, p, grad_c);
  pressure_gradient(DirectionalGradient{}, cloud, emps.list, emps.ref, p, grad_e);
  laplacian(ClassicLaplacian{}, cloud, classic.list, classic.ref, p, lap_c);
  laplacian(InstantaneousLaplacian{}, cloud, emps.list, emps.ref, p, lap_e);
  Comparison difference, scale;
  for (std::size_t i : inside) {
    difference.n = std::max(difference.n, std::abs(n_e[i] - n_c[i]));
    scale.n = std::max(scale.n, std::abs(n_c[i]));
    difference.div = std::max(difference.div, std::abs(div_e[i] - div_c[i]));
    scale.div = std::max(scale.div, std::abs(div_c[i]));
    difference.grad = std::max(difference.grad, (grad_e[i] - grad_c[i]).norm());
    scale.grad = std::max(scale.grad, grad_c[i].norm());
    difference.lap = std::max(difference.lap, std::abs(lap_e[i] - lap_c[i]));
    scale.lap = std::max(scale.lap, std::abs(lap_c[i]));
  }
  return {difference.n / scale.n, difference.div / scale.div, difference.grad / scale.grad,
          difference.lap / scale.lap};
}

} // namespace

TEST_CASE("all diameters equal: EMPS equals classic on a perfect lattice interior", "[emps]") {
  const ParticleCloud<2> cloud = square_block<2>(30, l0);
  const Comparison d = compare_emps_with_classic(cloud, interior<2>(cloud, 30, l0, 2 * 3.1));
  CHECK(d.n <= 1e-14);
  CHECK(d.div <= 1e-12);
  CHECK(d.grad <= 1e-12);
  CHECK(d.lap <= 1e-12);
}

TEST_CASE("all diameters equal: the area free-surface test equals the number-density test",
          "[emps]") {
  // On the same block, perfect and jittered: V_j = l0^2 for all, so sum V_j w = l0^2 n and V0 =
  // l0^2 n0.
  for (const double amplitude : {0.0, 0.3}) {
    ParticleCloud<2> cloud = square_block<2>(30, l0);
    jitter(cloud, amplitude, l0, 23);
    const ClassicLists classic(cloud, params);
    const EmpsLists emps(cloud, params);
    std::vector<double> n_c(cloud.size()), n_e(cloud.size());
    number_density(classic.list, n_c);
    number_density(emps.list, n_e);
    std::vector<char> by_density(cloud.size()), by_area(cloud.size());
    detect_free_surface(NumberDensitySurface{}, cloud, classic.list, classic.ref, n_c, by_density);
    detect_free_surface(AreaSurface{}, cloud, emps.list, emps.ref, n_e, by_area);
    int differ = 0, flagged = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      differ += by_density[i] != by_area[i];
      flagged += by_density[i];
    }
    INFO("jitter " << amplitude << " l0: " << flagged << " flagged, " << differ << " differ");
    CHECK(flagged > 0);
    CHECK(differ == 0);
  }
}

TEST_CASE("all diameters equal: EMPS differs from classic on a jittered lattice (reported)",
          "[emps]") {
  for (const double amplitude : {0.1, 0.2, 0.3}) {
    ParticleCloud<2> cloud = square_block<2>(30, l0);
    jitter(cloud, amplitude, l0, 17);
    const Comparison d = compare_emps_with_classic(cloud, interior<2>(cloud, 30, l0, 2 * 3.1 + 1));
    WARN("jitter " << amplitude
                   << " l0: largest |EMPS - classic| / largest |classic| over the interior: n "
                   << d.n << ", div " << d.div << ", grad " << d.grad << ", lap " << d.lap);
    CHECK(d.n <=
          1e-14); // equal diameters: the averaged radius and length-ratio weight change nothing
    CHECK(d.div > 1e-6);
    CHECK(d.grad > 1e-6);
    CHECK(d.lap > 1e-6);
  }
}

TEMPLATE_LIST_TEST_CASE("gradient: pressure_gradient gives the bits of the policy on p^",
                        "[gradient]", policy_types_t<GradientPolicy>) {
  // Every policy run by pressure_gradient and directly on a p^ from minimum_neighbour_pressure
  // (branch-free), with dummy particles and pairs beyond re_n in the cloud.
  ParticleCloud<2> cloud = square_block<2>(16, l0);
  jitter(cloud, 0.3, l0, 5);
  for (std::size_t i = 0; i < cloud.size(); i += 7)
    cloud.kind[i] = ParticleKind::dummy;
  std::vector<double> p(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    p[i] = 1.0e3 * test_field<2>(cloud.position[i]);
  const EmpsLists lists(cloud, params);
  const auto grad = gradient_of(TestType{}, cloud, lists.list, lists.ref, p);
  std::vector<double> p_hat(cloud.size());
  minimum_neighbour_pressure<2>(cloud, lists.list, p, p_hat);
  std::size_t lowered = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    lowered += p_hat[i] < p[i];
    const Vec<2> expected = TestType{}.template at<2>(i, lists.list.of(i), p, p_hat, lists.ref);
    CHECK(grad[i].x() == expected.x());
    CHECK(grad[i].y() == expected.y());
  }
  CHECK(lowered > cloud.size() / 2); // the minimum is taken over real neighbours
}
