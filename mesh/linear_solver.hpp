#pragma once
// The linear solvers of the pressure Poisson equation, chosen at run time:
//   "petsc":   PETSc KSP on a distributed mesh (DMDA), configured through PETSc's options database
//              (default -ksp_type cg -pc_type hypre (BoomerAMG), relative tolerance 1e-10 on the true residual; any
//              option overrides it), so that the solve runs unchanged under mpirun;
//   "cholmod": SuiteSparse CHOLMOD's sparse Cholesky factorisation through Eigen, a direct solve of
//              the active unknowns that keeps its symbolic analysis while they (and so the sparsity
//              pattern) do not change.
// Both solve the same system (poisson_system.hpp), so they give the same pressure to within the
// iterative solver's tolerance.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/poisson_system.hpp"

namespace gs::mesh {

struct SolveReport {
  int iterations = 0;     // 1 for a direct solve
  double residual = 0.0;  // |A p - b| / |b| (0 when b = 0)
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Solves the system; p holds the initial guess (the previous pressure) and receives the solution
  // on every MPI rank.
  virtual SolveReport solve(const PoissonSystem& system, std::vector<double>& p) = 0;
  // One line for the log (e.g. the KSP and PC types in use).
  [[nodiscard]] virtual std::string describe() const = 0;
};

// kind: "petsc" or "cholmod". petsc_options: inserted into PETSc's options database before the
// solver reads it (e.g. "-ksp_type cg -pc_type hypre"). serial: PETSc on this process only
// (PETSC_COMM_SELF) instead of all ranks.
std::unique_ptr<LinearSolver> make_linear_solver(std::string_view kind, const std::string& petsc_options = "",
                                                 bool serial = false);

// |A p - b| / |b| of a system (0 when b = 0).
double relative_residual(const PoissonSystem& system, const std::vector<double>& p);

}  // namespace gs::mesh
