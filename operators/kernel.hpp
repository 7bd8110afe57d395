// Weight function of Koshizuka & Oka (1996), Nucl. Sci. Eng. 123:421:
//   w(r, R) = R / r - 1   for 0 < r < R,   0 otherwise.
// Written as max(w, 0) = (w + |w|) / 2 with w = R / r - 1 (the same value for every r > 0, exactly:
// fl(R / r) <= 1 for r >= R, and w + w, w / 2 are exact) so that the pair loops have no
// unpredictable branch at the cut-off radius.
#pragma once

#include <cmath>

namespace mpslab {

inline double weight(double r, double R) {
  const double w = R / r - 1.0;
  return r > 0.0 ? 0.5 * (w + std::fabs(w)) : 0.0;
}

} // namespace mpslab
