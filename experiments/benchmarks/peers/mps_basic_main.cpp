// A command-line entry point for MPS-Basic (https://github.com/MPS-Basic/MPS-Basic) built by
// peers.sh without its fetched dependencies: MPS-Basic's own main parses its arguments with
// p-ranav/argparse, which Debian does not package. Usage: mps_basic SETTINGS.yml OUTPUT_DIR. The
// simulation is MPS-Basic's own Simulation class, unchanged.
#include "simulation.hpp"

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: mps_basic SETTINGS.yml OUTPUT_DIR\n";
    return 2;
  }
  std::filesystem::path settings = argv[1];
  std::filesystem::path output = argv[2];
  if (!std::filesystem::exists(settings)) {
    std::cerr << "mps_basic: settings file " << settings << " not found\n";
    return 2;
  }
  std::filesystem::create_directories(output);
  Simulation simulation(settings, output);
  simulation.run();
  return 0;
}
