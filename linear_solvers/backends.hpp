// Factories of the backends, one per .cpp file; registry.cpp lists them by name. Internal to
// linear_solvers/.
#pragma once

#include "linear_solvers/linear_solver.hpp"

#include <memory>

namespace mpslab {

std::unique_ptr<LinearSolver> make_eigen_cg_jacobi(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_eigen_cg_ic(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_eigen_bicgstab_jacobi(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_eigen_bicgstab_ilut(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_pcg_block_mic(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_pcg_symmetrised_mic(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_cholmod(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_umfpack(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_petsc(const LinearSolverSettings& settings);

} // namespace mpslab
