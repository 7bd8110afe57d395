# linear_solvers: one interface, a registry by name, backends Eigen, SuiteSparse, PETSc.
file(GLOB MPSLAB_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mpslab_linear_solvers STATIC ${MPSLAB_SOLVER_SOURCES})
target_include_directories(mpslab_linear_solvers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpslab_linear_solvers PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE mpslab_suitesparse PkgConfig::PETSC MPI::MPI_C)
# mpi.h would pull in Open MPI's deprecated C++ bindings (and a libmpi_cxx link dependency) in C++ files.
target_compile_definitions(mpslab_linear_solvers PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
