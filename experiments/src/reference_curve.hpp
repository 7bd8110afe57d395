// A measured curve y(x) that a run is compared with: the Martin & Moyce (1952) surge front Z(T) and
// residual column height H(tau) of experiments/dam_break/reference/.
//
// The file is a CSV: '#' comment lines and blank lines anywhere, then a header of two column names
// (e.g. "T,Z"), then at least two rows of two finite numbers with x strictly increasing. A UTF-8
// byte-order mark and CRLF line ends are accepted.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mpslab {

// "path:line: what was expected, got what", or "path: ..." for the file as a whole.
class ReferenceFileError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct ReferenceCurve {
  std::vector<double> x, y;
};

// Throws ReferenceFileError.
ReferenceCurve read_reference_curve(const std::string& path);

} // namespace mpslab
