// MPS-Basic's CSV particle loader needs ben-strasser/fast-cpp-csv-parser, which Debian does not
// package; peers.sh feeds MPS-Basic a .prof file, and this loader in its place refuses a .csv one.
#include "particles_loader/csv.hpp"

#include <cstdlib>
#include <iostream>

using ParticlesLoader::Csv;

Csv::Csv() = default;
Csv::~Csv() = default;

std::pair<double, Particles> Csv::load(const fs::path& path, double) {
  std::cerr << "mps_basic (built by mpslab's peers.sh): " << path
            << ": CSV particle files are not supported in this build; give a .prof file\n";
  std::exit(2);
}
