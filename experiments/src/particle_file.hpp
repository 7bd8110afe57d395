// Particle files: a run can start from a CSV cloud instead of the builders (docs/architecture.md
// "Config, runs, outputs").
//
//   kind,diameter,density,x,y,u,v,group
//   fluid,0.005,1000,0.0025,0.0025,0,0,-1
//
// kind is fluid, soil, wall or dummy; SI units; group is -1 for none. Every row is validated: a bad
// row is an error naming the file, line and column, and nothing runs.
#pragma once

#include "experiments/src/config.hpp"
#include "operators/particle_cloud.hpp"

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpslab {

class ParticleFileError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// `lines`, if given, receives the file line of each particle.
ParticleCloud<2> read_particle_file(const std::string& path, std::vector<int>* lines = nullptr);
// The same from a stream; `name` stands for the file in messages (the fuzzing harness reads from
// memory).
ParticleCloud<2> read_particle_file(std::istream& in, const std::string& name,
                                    std::vector<int>* lines = nullptr);

// The cloud against the run it starts (particle_file_checks.cpp): at least one fluid particle, no
// two particles closer than half the smaller diameter, no fluid or soil particle inside a wall or
// outside the domain.
void check_particle_file(const ParticleCloud<2>& cloud, const std::vector<int>& lines,
                         const RunConfig& config, const std::string& path);
void write_particle_file(const std::string& path, const ParticleCloud<2>& cloud);

} // namespace mpslab
