// The PETSc + MPI process state, wrapped once (PETSc manual, "Running PETSc programs":
// PetscInitialize must be called once per process, before any PETSc object, and PetscFinalize after
// the last one is destroyed).
//
//   int main(int argc, char** argv) {
//     mpslab::PetscSession petsc(argc, argv);   // first line: initialises MPI (if needed) and
//     PETSc
//     ...                                       // every solver is destroyed before `petsc` goes
//     out of scope
//   }
//
// The command line's PETSc options (-ppe_ksp_type gmres, -ppe_ksp_view, ...) enter PETSc's options
// database here. If PETSc was already initialised by someone else the session does nothing and
// finalises nothing. The `petsc` solver throws std::logic_error when no session is active. The
// header pulls in neither PETSc nor MPI.
#pragma once

namespace mpslab {

class PetscSession {
public:
  PetscSession(int& argc, char**& argv);
  PetscSession(); // no command-line options (tests)
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

  // PETSc is initialised and not yet finalised in this process.
  static bool active();

private:
  bool owns_ = false;
};

// MPI_COMM_WORLD rank and size; 0 and 1 when MPI is not (or no longer) initialised.
int mpi_rank();
int mpi_size();

} // namespace mpslab
