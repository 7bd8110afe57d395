// The dam break against Martin & Moyce (1952): J. C. Martin and W. J. Moyce, "An experimental study
// of the collapse of liquid columns on a rigid horizontal plane", Phil. Trans. R. Soc. Lond. A
// 244(882):312-324, 1952. A column of width a and height n^2 a collapses at t = 0.
//
//   surge front       Z = x / a          against T   = t sqrt(2 g / a)   (their Table 2)
//   front speed       dZ/dT, the least-squares slope of Z(T) over 1.8 <= T <= 3.3, of the run
//                     and of the data alike
//   residual column   H = eta / (n^2 a)  against tau = t sqrt(g / a)     (their Table 6)
//
// x is the front_x column of timeseries.csv (the largest fluid centre x within 2 l0 of the floor,
// plus l0/2) and eta the residual_height column (the highest fluid centre within 2 l0 of the left
// wall, plus l0/2). The front is compared with and without a time shift (|dT| <= 0.3: the
// experiment's gate was opened by hand); the residual height with no shift, on the reference's tau
// range as far as the run reaches.
#pragma once

#include "experiments/src/config.hpp"
#include "operators/particle_cloud.hpp"

#include <nlohmann/json.hpp>

#include <span>
#include <vector>

namespace mpslab {

// eta: the highest fluid centre y within 2 l0 of the left wall's inner face (x = 0), plus l0/2,
// from the floor's inner face (y = 0). NaN without such particles.
double residual_height(const ParticleCloud<2>& cloud, double l0);

// The least-squares slope of y(x) over the points with lo <= x <= hi; NaN with fewer than two.
double least_squares_slope(std::span<const double> x, std::span<const double> y, double lo,
                           double hi);

// Adds the martin_moyce_* entries of summary.json "validation" from the time-series rows (columns
// of run_record.hpp's series), for the references that output.front_reference and
// output.residual_reference name.
void martin_moyce_validation(const RunConfig& config, const std::vector<std::vector<double>>& rows,
                             nlohmann::json& validation);

} // namespace mpslab
