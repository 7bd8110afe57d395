// Operator-accuracy study (experiments/operator_accuracy/README.md): errors of the gradient,
// divergence and Laplacian policies against exact values, on a square (2-D) or cubic (3-D)
// lattice, jittered lattices and a two-size arrangement, under refinement with re fixed in units
// of l0; observed orders fitted with GSL (log error against log l0).
//
//   operator_accuracy --out DIR [--dimension 2|3] [--resolutions 24,34,...]
//                     [--jitter 0.1,0.2,0.3] [--seed 12345] [--re-n 2.1] [--re-lap 3.1]
//                     [--grain-ratio 5]
//
// Writes DIR/errors.csv, DIR/fits.csv and DIR/run.txt (results.cpp). Exit 2 on a bad command
// line, 3 on a failure during the study.
#include "operator_accuracy.hpp"

#include <gsl/gsl_rng.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>

using namespace mpslab::operator_accuracy;

namespace {

// Every resolution: its arrangements, each measured and then dropped (one resolution in memory).
template <int D>
std::vector<Row> run_study(const Settings& s) {
  const std::vector<Field<D>> fields = test_fields<D>(s.box);
  std::vector<Row> rows;
  const std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                              &gsl_rng_free);
  for (const int n : s.resolutions) {
    const auto start = std::chrono::steady_clock::now();
    std::size_t particles = 0;
    for (const Arrangement<D>& arrangement : arrangements<D>(s, n, rng.get())) {
      measure<D>(s, arrangement, n, fields, rows);
      particles = std::max(particles, arrangement.cloud.size());
    }
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    std::cerr << "n = " << n << " done (" << particles << " particles, " << took.count() << " s)\n";
  }
  return rows;
}

} // namespace

int main(int argc, char** argv) {
  Settings s;
  try {
    s = parse_settings(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "operator_accuracy: " << e.what() << '\n';
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    std::filesystem::create_directories(s.out);
    const std::vector<Row> rows = s.dimension == 3 ? run_study<3>(s) : run_study<2>(s);
    write_errors(s, rows);
    write_fits(s, rows);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    write_run_info(s, took.count());
  } catch (const std::exception& e) {
    std::cerr << "operator_accuracy: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
