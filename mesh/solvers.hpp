#pragma once
// The factories behind make_linear_solver (linear_solver.hpp), one per library.
#include <memory>
#include <string>

#include "mesh/linear_solver.hpp"

namespace gs::mesh {

std::unique_ptr<LinearSolver> make_cholmod_solver();
std::unique_ptr<LinearSolver> make_petsc_solver(const std::string& options, bool serial);

// Starts PETSc (and MPI) once per process if nothing has, and finalises it at exit.
void ensure_petsc();
// This process's rank and the number of ranks of PETSC_COMM_WORLD (starts PETSc).
int petsc_rank();
int petsc_size();
// Ends every rank of PETSC_COMM_WORLD (MPI_Abort) when PETSc runs; returns otherwise.
void abort_ranks(int code);

}  // namespace gs::mesh
