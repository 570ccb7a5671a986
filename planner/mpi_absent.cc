// planner-mpi in a build without MPI (CMake did not find it): says so and
// how to get it, and exits with EXIT_USAGE (docs/exit-codes.md), whatever
// the command line.
#include <iostream>

#include "core/load/exit_codes.h"

int main() {
  std::cerr << "planner-mpi: this build has no MPI: CMake found no MPI C++ library when it was configured.\n"
               "planner-mpi: install one (Debian: apt-get install libopenmpi-dev openmpi-bin, or "
               "scripts/install-deps.sh) and configure again; or use `planner --threads N` on one machine\n";
  return pddl::EXIT_USAGE;
}
