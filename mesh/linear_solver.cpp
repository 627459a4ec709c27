#include "mesh/linear_solver.hpp"

#include <cmath>
#include <stdexcept>

#include "mesh/solvers.hpp"

namespace gs::mesh {

double relative_residual(const PoissonSystem& s, const std::vector<double>& p) {
  double r2 = 0.0, b2 = 0.0;
  for (int k = 0; k < s.grid.nz; ++k)
    for (int i = 0; i < s.grid.nx; ++i) {
      const std::size_t c = s.grid.cell(i, k);
      const double r = s.apply(p, i, k) - s.rhs[c];
      r2 += r * r;
      b2 += s.rhs[c] * s.rhs[c];
    }
  return b2 > 0.0 ? std::sqrt(r2 / b2) : 0.0;
}

std::unique_ptr<LinearSolver> make_linear_solver(std::string_view kind, const std::string& petsc_options, bool serial) {
  if (kind == "cholmod") return make_cholmod_solver();
  if (kind == "petsc") return make_petsc_solver(petsc_options, serial);
  throw std::invalid_argument("mesh: unknown linear solver '" + std::string(kind) + "' (petsc or cholmod)");
}

}  // namespace gs::mesh
