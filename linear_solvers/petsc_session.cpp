// PetscSession and the MPI rank helpers (see petsc_session.hpp).
#include "linear_solvers/petsc_session.hpp"

#include <mpi.h>
#include <petscsys.h>

#include <stdexcept>
#include <string>

namespace mpslab {
namespace {

void initialise(int* argc, char*** argv) {
  if (PetscFinalizeCalled)
    throw std::logic_error(
        "PetscSession: PETSc was already finalised in this process; it cannot restart");
  const PetscErrorCode error = PetscInitialize(argc, argv, nullptr, nullptr);
  if (error != 0)
    throw std::runtime_error("PetscInitialize failed with PETSc error " + std::to_string(error));
}

} // namespace

PetscSession::PetscSession(int& argc, char**& argv) {
  if (PetscInitializeCalled)
    return;
  initialise(&argc, &argv);
  owns_ = true;
}

PetscSession::PetscSession() {
  if (PetscInitializeCalled)
    return;
  initialise(nullptr, nullptr);
  owns_ = true;
}

PetscSession::~PetscSession() {
  if (owns_ && !PetscFinalizeCalled)
    PetscFinalize(); // also finalises MPI if PETSc initialised it
}

bool PetscSession::active() {
  return PetscInitializeCalled && !PetscFinalizeCalled;
}

namespace {

bool mpi_running() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

} // namespace

int mpi_rank() {
  if (!mpi_running())
    return 0;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int mpi_size() {
  if (!mpi_running())
    return 1;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

} // namespace mpslab
