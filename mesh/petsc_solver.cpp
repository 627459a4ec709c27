// PETSc KSP on a DMDA that matches the grid: every rank assembles the rows it owns (all ranks hold
// the whole system, as they hold all particles), KSP solves in parallel, and the solution is
// gathered in natural order on every rank.
#include <fmt/format.h>
#include <petscdmda.h>
#include <petscksp.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "mesh/petsc_support.hpp"
#include "mesh/solvers.hpp"

namespace gs::mesh {

namespace {

class PetscSolver final : public LinearSolver {
 public:
  PetscSolver(const std::string& options, bool serial) {
    ensure_petsc();  // before PETSC_COMM_WORLD is read: PetscInitialize sets it
    comm_ = serial ? PETSC_COMM_SELF : PETSC_COMM_WORLD;
    // The solver's own options database, so that two solvers in one process do not share options.
    petsc_check(PetscOptionsCreate(&options_), "PetscOptionsCreate");
    if (!options.empty()) petsc_check(PetscOptionsInsertString(options_, options.c_str()), "reading the options");
    const PetscOptionsScope scope(options_);
    petsc_check(KSPCreate(comm_, &ksp_), "KSPCreate");
    petsc_check(KSPSetType(ksp_, KSPCG), "KSPSetType");
    PC pc = nullptr;
    petsc_check(KSPGetPC(ksp_, &pc), "KSPGetPC");
    petsc_check(PCSetType(pc, PCHYPRE),
                "PCSetType");  // BoomerAMG: about half GAMG's CG iterations here (docs/performance.md)
    petsc_check(KSPSetTolerances(ksp_, 1e-10, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
    // The tolerance applies to the true residual, |b - A p| / |b|, as CHOLMOD's figure does.
    petsc_check(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    petsc_check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    petsc_check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
  }
  ~PetscSolver() override {
    destroy_grid();
    KSPDestroy(&ksp_);
    PetscOptionsDestroy(&options_);
  }
  PetscSolver(const PetscSolver&) = delete;
  PetscSolver& operator=(const PetscSolver&) = delete;

  [[nodiscard]] std::string_view name() const override { return "petsc"; }
  [[nodiscard]] std::string describe() const override {
    int size = 1;
    MPI_Comm_size(comm_, &size);
    return fmt::format("{}, {} MPI rank(s)", ksp_summary(ksp_), size);
  }

  SolveReport solve(const PoissonSystem& s, std::vector<double>& p) override {
    const PetscOptionsScope scope(options_);
    const Grid& g = s.grid;
    if (!da_ || g.nx != grid_.nx || g.nz != grid_.nz || g.periodic_x != grid_.periodic_x ||
        g.periodic_z != grid_.periodic_z)
      set_up_grid(g);
    assemble(s, p);
    petsc_check(KSPSetOperators(ksp_, A_, A_), "KSPSetOperators");
    petsc_check(KSPSolve(ksp_, b_, x_), "KSPSolve");
    KSPConvergedReason reason;
    petsc_check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
    if (reason < 0)
      throw std::runtime_error("petsc: the pressure solve diverged (KSPConvergedReason " + std::to_string(reason) +
                               "); try other -ksp_type / -pc_type options");
    PetscInt its = 0;
    petsc_check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
    // Global (PETSc) order -> natural order -> every rank.
    petsc_check(DMDAGlobalToNaturalBegin(da_, x_, INSERT_VALUES, natural_), "DMDAGlobalToNaturalBegin");
    petsc_check(DMDAGlobalToNaturalEnd(da_, x_, INSERT_VALUES, natural_), "DMDAGlobalToNaturalEnd");
    petsc_check(VecScatterBegin(to_all_, natural_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
    petsc_check(VecScatterEnd(to_all_, natural_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
    const PetscScalar* a = nullptr;
    petsc_check(VecGetArrayRead(all_, &a), "VecGetArrayRead");
    p.assign(a, a + g.cells());
    petsc_check(VecRestoreArrayRead(all_, &a), "VecRestoreArrayRead");
    return {static_cast<int>(its), relative_residual(s, p)};
  }

 private:
  // The rows this rank owns into A_, b_ and the initial guess x_ (p, when it fits the grid).
  void assemble(const PoissonSystem& s, const std::vector<double>& p) {
    const Grid& g = s.grid;
    petsc_check(MatZeroEntries(A_), "MatZeroEntries");
    PetscInt xs, ys, xm, ym;
    petsc_check(DMDAGetCorners(da_, &xs, &ys, nullptr, &xm, &ym, nullptr), "DMDAGetCorners");
    PetscScalar** b = nullptr;
    PetscScalar** x = nullptr;
    petsc_check(DMDAVecGetArray(da_, b_, &b), "DMDAVecGetArray");
    petsc_check(DMDAVecGetArray(da_, x_, &x), "DMDAVecGetArray");
    for (PetscInt k = ys; k < ys + ym; ++k)
      for (PetscInt i = xs; i < xs + xm; ++i) {
        const auto ii = static_cast<int>(i), kk = static_cast<int>(k);
        const std::size_t c = g.cell(ii, kk);
        MatStencil row{};
        row.i = i;
        row.j = k;
        MatStencil col[5];
        PetscScalar v[5];
        int n = 0;
        auto add = [&](PetscInt ci, PetscInt cj, double value) {
          col[n] = MatStencil{};
          col[n].i = ci;
          col[n].j = cj;
          v[n++] = value;
        };
        add(i, k, s.diag[c]);
        // Periodic DMDAs take i - 1 and i + 1 past the edges and wrap them.
        if (g.periodic_x || ii + 1 < g.nx) add(i + 1, k, -s.east[c]);
        if (g.periodic_x || ii > 0) add(i - 1, k, -s.east[g.cell(g.column(ii - 1), kk)]);
        if (g.periodic_z || kk + 1 < g.nz) add(i, k + 1, -s.north[c]);
        if (g.periodic_z || kk > 0) add(i, k - 1, -s.north[g.cell(ii, g.row(kk - 1))]);
        petsc_check(MatSetValuesStencil(A_, 1, &row, n, col, v, INSERT_VALUES), "MatSetValuesStencil");
        b[k][i] = s.rhs[c];
        x[k][i] = p.size() == g.cells() ? p[c] : 0.0;
      }
    petsc_check(DMDAVecRestoreArray(da_, b_, &b), "DMDAVecRestoreArray");
    petsc_check(DMDAVecRestoreArray(da_, x_, &x), "DMDAVecRestoreArray");
    petsc_check(MatAssemblyBegin(A_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    petsc_check(MatAssemblyEnd(A_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  }

  void set_up_grid(const Grid& g) {
    if (da_) petsc_check(KSPReset(ksp_), "KSPReset");  // operators of another size follow
    destroy_grid();
    grid_ = g;
    petsc_check(DMDACreate2d(comm_, g.periodic_x ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_NONE,
                             g.periodic_z ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_NONE, DMDA_STENCIL_STAR, g.nx, g.nz,
                             PETSC_DECIDE, PETSC_DECIDE, 1, 1, nullptr, nullptr, &da_),
                "DMDACreate2d");
    petsc_check(DMSetUp(da_), "DMSetUp");
    petsc_check(DMCreateMatrix(da_, &A_), "DMCreateMatrix");
    petsc_check(MatSetOption(A_, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
    petsc_check(DMCreateGlobalVector(da_, &b_), "DMCreateGlobalVector");
    petsc_check(VecDuplicate(b_, &x_), "VecDuplicate");
    petsc_check(DMDACreateNaturalVector(da_, &natural_), "DMDACreateNaturalVector");
    petsc_check(VecScatterCreateToAll(natural_, &to_all_, &all_), "VecScatterCreateToAll");
  }
  void destroy_grid() {
    if (!da_) return;
    VecScatterDestroy(&to_all_);
    VecDestroy(&all_);
    VecDestroy(&natural_);
    VecDestroy(&x_);
    VecDestroy(&b_);
    MatDestroy(&A_);
    DMDestroy(&da_);
  }

  MPI_Comm comm_ = MPI_COMM_NULL;
  PetscOptions options_ = nullptr;
  KSP ksp_ = nullptr;
  Grid grid_;
  DM da_ = nullptr;
  Mat A_ = nullptr;
  Vec b_ = nullptr, x_ = nullptr, natural_ = nullptr, all_ = nullptr;
  VecScatter to_all_ = nullptr;
};

}  // namespace

void ensure_petsc() {
  PetscBool initialised = PETSC_FALSE;
  PetscInitialized(&initialised);
  if (initialised) return;
  // No command-line arguments: options come from the case file and --set (isph.petsc_options).
  petsc_check(PetscInitializeNoArguments(), "PetscInitialize");
  std::atexit([] { PetscFinalize(); });
}

int petsc_rank() {
  ensure_petsc();
  int r = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &r);
  return r;
}

int petsc_size() {
  ensure_petsc();
  int s = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &s);
  return s;
}

void abort_ranks(int code) {
  PetscBool initialised = PETSC_FALSE;
  PetscInitialized(&initialised);
  if (initialised) MPI_Abort(PETSC_COMM_WORLD, code);
}

std::unique_ptr<LinearSolver> make_petsc_solver(const std::string& options, bool serial) {
  return std::make_unique<PetscSolver>(options, serial);
}

}  // namespace gs::mesh
