// The run folder of the operator-accuracy study:
//   errors.csv  one line per arrangement, neighbour list, operator, policy, field and resolution;
//   fits.csv    per arrangement, list, operator, policy and field: the errors at the finest l0 and
//               the observed orders, the GSL least-squares slope of log error against log l0 with
//               its standard error (scatter-estimated covariance);
//   run.txt     the command, the build and the settings.
// Both CSV files open with two comment lines (`# build: ...`, `# command: ...`).
#include "operator_accuracy.hpp"

#include "git_revision.hpp" // generated at build time (cmake/git_revision.cmake)

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>
#include <utility>

namespace mpslab::operator_accuracy {
namespace {

std::string command_line(const Settings& s) {
  std::string text;
  for (const std::string& word : s.command)
    text += (text.empty() ? "" : " ") + word;
  return text;
}

void write_provenance(std::ostream& out, const Settings& s) {
  out << "# build: " << MPSLAB_GIT_DESCRIBE << "\n# command: " << command_line(s) << '\n';
}

std::pair<double, double> observed_order(const std::vector<double>& l0,
                                         const std::vector<double>& error) {
  std::vector<double> x, y;
  for (std::size_t k = 0; k < l0.size(); ++k) {
    x.push_back(std::log(l0[k]));
    y.push_back(std::log(std::max(error[k], 1e-300)));
  }
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return {c1, std::sqrt(cov11)};
}

} // namespace

void write_errors(const Settings& s, const std::vector<Row>& rows) {
  std::ofstream errors(s.out + "/errors.csv");
  errors.precision(10);
  write_provenance(errors, s);
  errors << "arrangement,list,operator,policy,field,n,l0,particles,evaluated,l2,max\n";
  for (const Row& r : rows)
    errors << r.arrangement << ',' << r.list << ',' << r.op << ',' << r.policy << ',' << r.field
           << ',' << r.n << ',' << r.l0 << ',' << r.particles << ',' << r.evaluated << ','
           << r.errors.l2 << ',' << r.errors.max << '\n';
}

void write_fits(const Settings& s, const std::vector<Row>& rows) {
  std::ofstream fits(s.out + "/fits.csv");
  fits.precision(6);
  write_provenance(fits, s);
  fits << "arrangement,list,operator,policy,field,l0_finest,l2_finest,max_finest,order_l2,se_l2,"
          "order_max,se_max,note\n";
  for (const Row& key : rows) {
    if (key.n != s.resolutions.front())
      continue;
    std::vector<double> l0, l2, mx;
    for (const Row& r : rows)
      if (r.arrangement == key.arrangement && r.list == key.list && r.op == key.op &&
          r.policy == key.policy && r.field == key.field) {
        l0.push_back(r.l0);
        l2.push_back(r.errors.l2);
        mx.push_back(r.errors.max);
      }
    const bool round_off = *std::max_element(mx.begin(), mx.end()) < 1e-9;
    const auto [order_l2, se_l2] = observed_order(l0, l2);
    const auto [order_max, se_max] = observed_order(l0, mx);
    fits << key.arrangement << ',' << key.list << ',' << key.op << ',' << key.policy << ','
         << key.field << ',' << l0.back() << ',' << l2.back() << ',' << mx.back() << ',' << order_l2
         << ',' << se_l2 << ',' << order_max << ',' << se_max << ','
         << (round_off ? "exact to round-off" : "") << '\n';
  }
}

void write_run_info(const Settings& s, double seconds) {
  std::ofstream run(s.out + "/run.txt");
  run << "command: " << command_line(s) << "\nbuild: " << MPSLAB_GIT_DESCRIBE
      << "\ngit_revision: " << MPSLAB_GIT_REVISION << "\ncompiler: GNU " << __VERSION__
      << "\nbuild_type: " << MPSLAB_BUILD_TYPE << "\ndimension: " << s.dimension
      << "\nre_n: " << s.re_n << "\nre_lap: " << s.re_lap << "\nseed: " << s.seed
      << "\ngrain_ratio: " << s.grain_ratio << "\nbox: " << s.box << " m\nwall_time_s: " << seconds
      << '\n';
}

} // namespace mpslab::operator_accuracy
