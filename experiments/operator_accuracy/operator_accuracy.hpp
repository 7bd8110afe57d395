// The operator-accuracy study (experiments/operator_accuracy/README.md), in 2-D or 3-D: errors of
// the gradient, divergence and Laplacian policies against exact values on a square (cubic)
// lattice, jittered lattices and a two-size arrangement, under refinement with re fixed in units
// of l0; observed orders fitted with GSL (log error against log l0).
//
//   settings.cpp      the command line
//   test_fields.cpp   the analytic fields with their exact derivatives
//   arrangements.cpp  the particle arrangements of one resolution
//   measure.cpp       the operators on one arrangement, per neighbour list, and their errors
//   results.cpp       errors.csv, fits.csv (the fitted orders) and run.txt
#pragma once

#include "operators/particle_cloud.hpp"
#include "operators/vec.hpp"

#include <gsl/gsl_rng.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace mpslab::operator_accuracy {

struct Settings {
  std::string out;
  int dimension = 2;
  std::vector<int> resolutions; // particles per box side; default: default_resolutions(dimension)
  std::vector<double> jitter{0.1, 0.2, 0.3}; // in l0
  unsigned long seed = 12345;
  double re_n = 2.1, re_lap = 3.1;
  double grain_ratio = 5.0;
  double box = 1.0; // m, the side of the square (cube)
  std::vector<std::string> command;
};

// 2-D: n = 24 ... 272 (factor sqrt 2, at most 74,000 particles); 3-D: n = 20 ... 66 (at most
// 287,496 particles), so that the middle half of the box stays at least 5 l0 from the walls.
std::vector<int> default_resolutions(int dimension);

// Throws std::invalid_argument with the option and what was expected.
Settings parse_settings(int argc, char** argv);

// An analytic test field with its exact derivatives: a scalar p for the gradient and the
// Laplacian, a vector u for the divergence.
template <int D>
struct Field {
  std::string name;
  std::function<double(const Vec<D>&)> p;
  std::function<Vec<D>(const Vec<D>&)> grad_p;
  std::function<double(const Vec<D>&)> lap_p;
  std::function<Vec<D>(const Vec<D>&)> u;
  std::function<double(const Vec<D>&)> div_u;
};

// `sin` and `quadratic` on a box of side B (test_fields.cpp gives the formulas).
template <int D>
std::vector<Field<D>> test_fields(double B);

template <int D>
struct Arrangement {
  std::string name;
  ParticleCloud<D> cloud;
  double l0;
};

// The arrangements of resolution n: lattice, jitter_a for each a of s.jitter, two_size.
template <int D>
std::vector<Arrangement<D>> arrangements(const Settings& s, int n, gsl_rng* rng);

struct Errors {
  double l2 = 0, max = 0; // relative: ||e|| / ||exact|| over the evaluated particles
};

struct Row {
  std::string arrangement, list, op, policy, field;
  int n;
  double l0;
  std::size_t particles, evaluated;
  Errors errors;
};

// Every operator policy on one arrangement, for each neighbour list the arrangement calls for
// (uniform/none for one size; also the averaged radius with each weight for two sizes).
template <int D>
void measure(const Settings& s, const Arrangement<D>& arrangement, int n,
             const std::vector<Field<D>>& fields, std::vector<Row>& rows);

void write_errors(const Settings& s, const std::vector<Row>& rows);
void write_fits(const Settings& s, const std::vector<Row>& rows);
void write_run_info(const Settings& s, double seconds);

} // namespace mpslab::operator_accuracy
