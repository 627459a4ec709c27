// Run under mpirun: the PETSc pressure solve distributed over all ranks (DMDA) gives the pressure of
// the same solve on one rank, to within the solver's tolerance. Exits non-zero otherwise.
//   mpirun -np 2 gravelsph_mpi_same_pressure 2
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "manufactured_poisson.hpp"
#include "mesh/linear_solver.hpp"
#include "mesh/solvers.hpp"

int main(int argc, char** argv) {
  const int expected = argc > 1 ? std::atoi(argv[1]) : 1;
  const int rank = gs::mesh::petsc_rank(), size = gs::mesh::petsc_size();
  gs::testing::ManufacturedPoisson m(48);
  std::vector<double> distributed, serial;
  const auto all = gs::mesh::make_linear_solver("petsc", "", false);
  const auto one = gs::mesh::make_linear_solver("petsc", "", true);
  const auto ra = all->solve(m.system, distributed);
  const auto r1 = one->solve(m.system, serial);
  double diff = 0.0, scale = 0.0;
  for (std::size_t c = 0; c < serial.size(); ++c) {
    diff = std::max(diff, std::abs(distributed[c] - serial[c]));
    scale = std::max(scale, std::abs(serial[c]));
  }
  const bool ok = size == expected && distributed.size() == serial.size() && diff < 1e-8 * scale &&
                  ra.residual < 1e-9 && r1.residual < 1e-9 && m.max_error(distributed) < 1e-3;
  std::printf(
      "rank %d of %d: %s: %d iterations, residual %.2e; one rank: %d iterations, residual %.2e; largest "
      "difference %.2e of %.3f: %s\n",
      rank, size, all->describe().c_str(), ra.iterations, ra.residual, r1.iterations, r1.residual, diff, scale,
      ok ? "same" : "DIFFERENT (or wrong number of ranks)");
  return ok ? 0 : 1;
}
