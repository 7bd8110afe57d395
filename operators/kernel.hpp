// Weight function of Koshizuka & Oka (1996), Nucl. Sci. Eng. 123:421:
//   w(r, R) = R / r - 1   for 0 < r < R,   0 otherwise.
#pragma once

namespace mpslab {

inline double weight(double r, double R) {
  return (r > 0.0 && r < R) ? R / r - 1.0 : 0.0;
}

} // namespace mpslab
