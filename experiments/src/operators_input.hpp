// The particle cloud of `mpslab operators` (operators_command.hpp for its columns): read from CSV,
// every particle checked, or a CommandError that names the file and line.
#pragma once

#include "operators/particle_cloud.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace mpslab {

// A bad input file or policy of the command: exit code 2.
class CommandError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Positions and sizes beyond this (m) are refused: the neighbour grid spans the cloud's extent.
constexpr double max_coordinate = 1e4;

struct InputCloud {
  ParticleCloud<2> cloud;
  std::vector<std::size_t> line; // file line of each particle
};

// The cloud of a CSV file with the columns of operators_command.hpp; CommandError otherwise.
InputCloud read_operator_cloud(const std::string& path);

} // namespace mpslab
