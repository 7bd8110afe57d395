// Every gradient, divergence and Laplacian policy (the type lists of operators/policies.hpp, so a
// new policy is measured without a change here) on one arrangement, with the reference values of
// operators/reference_values.hpp; relative L2 and max errors over the particles whose centre lies
// in the middle half of the box along every axis (a fixed region under refinement).
#include "operator_accuracy.hpp"

#include "operators/policies.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>

namespace mpslab::operator_accuracy {
namespace {

class ErrorNorm {
public:
  void add(double error, double exact) {
    e2_ += error * error;
    x2_ += exact * exact;
    e_max_ = std::max(e_max_, std::abs(error));
    x_max_ = std::max(x_max_, std::abs(exact));
  }
  Errors relative() const { return {std::sqrt(e2_ / x2_), e_max_ / x_max_}; }

private:
  double e2_ = 0, x2_ = 0, e_max_ = 0, x_max_ = 0;
};

template <class R, class S, int D>
void measure_list(const Settings& s, const Arrangement<D>& arrangement, int n,
                  const std::vector<Field<D>>& fields, std::vector<Row>& rows) {
  const ParticleCloud<D>& cloud = arrangement.cloud;
  const NeighbourParams params{s.re_n, s.re_lap, arrangement.l0};
  NeighbourList<D> list;
  build_neighbour_list<R, S>(cloud, params, list);
  const ReferenceValues ref = reference_values<R, S, D>(cloud, params);
  const std::string list_name = std::string(R::name) + "/" + std::string(S::name);
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec<D>& x = cloud.position[i];
    if (x.minCoeff() >= 0.25 * s.box && x.maxCoeff() <= 0.75 * s.box)
      inside.push_back(i);
  }
  const std::size_t N = cloud.size();
  for (const Field<D>& field : fields) {
    std::vector<double> p(N), div(N), lap(N);
    std::vector<Vec<D>> u(N), grad(N);
    for (std::size_t i = 0; i < N; ++i) {
      p[i] = field.p(cloud.position[i]);
      u[i] = field.u(cloud.position[i]);
    }
    auto record = [&](std::string op, std::string_view policy, const ErrorNorm& norm) {
      rows.push_back({arrangement.name, list_name, std::move(op), std::string(policy), field.name,
                      n, arrangement.l0, N, inside.size(), norm.relative()});
    };
    [&]<class... G>(std::tuple<G...>*) {
      (
          [&] {
            pressure_gradient(G{}, cloud, list, ref, p, grad);
            ErrorNorm norm;
            for (std::size_t i : inside) {
              const Vec<D> exact = field.grad_p(cloud.position[i]);
              norm.add((grad[i] - exact).norm(), exact.norm());
            }
            record("gradient", G::name, norm);
          }(),
          ...);
    }(static_cast<policy_types_t<GradientPolicy>*>(nullptr));
    {
      // Diagnostic, not a policy: the classic gradient with p_i in place of p^_i, (d/n0) sum (p_j -
      // p_i) r w / r^2, to separate what the minimum pressure adds to the classic gradient's error
      // from the normalisation's share.
      ErrorNorm norm;
      for (std::size_t i : inside) {
        Vec<D> sum = Vec<D>::Zero();
        for (const auto& pair : list.of(i))
          sum += ((p[pair.j] - p[i]) * pair.w_n / pair.r2) * pair.r;
        const Vec<D> value = ref.n0[i] > 0.0 ? Vec<D>(sum * (D / ref.n0[i])) : Vec<D>::Zero();
        const Vec<D> exact = field.grad_p(cloud.position[i]);
        norm.add((value - exact).norm(), exact.norm());
      }
      record("gradient", "classic_without_p_min (diagnostic)", norm);
    }
    [&]<class... Dv>(std::tuple<Dv...>*) {
      (
          [&] {
            divergence(Dv{}, cloud, list, ref, u, div);
            ErrorNorm norm;
            for (std::size_t i : inside) {
              const double exact = field.div_u(cloud.position[i]);
              norm.add(div[i] - exact, exact);
            }
            record("divergence", Dv::name, norm);
          }(),
          ...);
    }(static_cast<policy_types_t<DivergencePolicy>*>(nullptr));
    [&]<class... L>(std::tuple<L...>*) {
      (
          [&] {
            laplacian(L{}, cloud, list, ref, p, lap);
            ErrorNorm norm;
            for (std::size_t i : inside) {
              const double exact = field.lap_p(cloud.position[i]);
              norm.add(lap[i] - exact, exact);
            }
            record("laplacian", L::name, norm);
          }(),
          ...);
    }(static_cast<policy_types_t<LaplacianPolicy>*>(nullptr));
  }
}

} // namespace

template <int D>
void measure(const Settings& s, const Arrangement<D>& arrangement, int n,
             const std::vector<Field<D>>& fields, std::vector<Row>& rows) {
  measure_list<UniformRadius, NoWeightScaling, D>(s, arrangement, n, fields, rows);
  if (arrangement.name != "two_size")
    return; // one diameter: every list is the classic one (tested)
  measure_list<AveragedRadius, NoWeightScaling, D>(s, arrangement, n, fields, rows);
  measure_list<AveragedRadius, LengthRatioWeight, D>(s, arrangement, n, fields, rows);
  measure_list<AveragedRadius, VolumeRatioWeight, D>(s, arrangement, n, fields, rows);
}

template void measure<2>(const Settings&, const Arrangement<2>&, int, const std::vector<Field<2>>&,
                         std::vector<Row>&);
template void measure<3>(const Settings&, const Arrangement<3>&, int, const std::vector<Field<3>>&,
                         std::vector<Row>&);

} // namespace mpslab::operator_accuracy
