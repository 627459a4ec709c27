// The projection's pressure operator and its linear solvers (mesh/projection.hpp, linear_solver.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "manufactured_poisson.hpp"
#include "mesh/linear_solver.hpp"

namespace {

double solve_error(int n, const char* solver) {
  gs::testing::ManufacturedPoisson m(n);
  std::vector<double> p;
  const auto s = gs::mesh::make_linear_solver(solver);
  s->solve(m.system, p);
  return m.max_error(p);
}

// Variable coefficient, a Neumann wall and a ghost-fluid free surface between cell centres: the
// largest error over the fluid cells falls by about 4 per halving of the cell.
TEST(PoissonOperator, ManufacturedSolutionConvergesAtSecondOrder) {
  const double e16 = solve_error(16, "cholmod"), e32 = solve_error(32, "cholmod"), e64 = solve_error(64, "cholmod");
  const double order1 = std::log2(e16 / e32), order2 = std::log2(e32 / e64);
  std::printf("manufactured Poisson: max error %.3e, %.3e, %.3e at 16, 32, 64 cells: orders %.2f, %.2f\n", e16, e32,
              e64, order1, order2);
  EXPECT_GT(order1, 1.7);
  EXPECT_GT(order2, 1.7);
  EXPECT_LT(e64, 1e-3);
}

TEST(LinearSolvers, PetscAndCholmodGiveTheSamePressure) {
  gs::testing::ManufacturedPoisson m(48);
  std::vector<double> direct, iterative;
  const auto cholmod = gs::mesh::make_linear_solver("cholmod");
  const auto petsc = gs::mesh::make_linear_solver("petsc", "", true);
  const auto rc = cholmod->solve(m.system, direct);
  const auto rp = petsc->solve(m.system, iterative);
  ASSERT_EQ(direct.size(), iterative.size());
  double diff = 0.0, scale = 0.0;
  for (std::size_t c = 0; c < direct.size(); ++c) {
    diff = std::max(diff, std::abs(direct[c] - iterative[c]));
    scale = std::max(scale, std::abs(direct[c]));
  }
  std::printf("%s: residual %.2e; %s: %d iterations, residual %.2e; largest difference %.2e of %.3f\n",
              cholmod->describe().c_str(), rc.residual, petsc->describe().c_str(), rp.iterations, rp.residual, diff,
              scale);
  EXPECT_LT(rc.residual, 1e-12);
  EXPECT_LT(rp.residual, 1e-9);
  EXPECT_LT(diff, 1e-8 * scale);
}

TEST(LinearSolvers, PetscTakesItsOptionsFromTheOptionsString) {
  gs::testing::ManufacturedPoisson m(16);
  std::vector<double> p;
  const auto petsc = gs::mesh::make_linear_solver("petsc", "-ksp_type gmres -pc_type jacobi -ksp_rtol 1e-11", true);
  petsc->solve(m.system, p);
  const std::string d = petsc->describe();
  EXPECT_NE(d.find("gmres"), std::string::npos) << d;
  EXPECT_NE(d.find("jacobi"), std::string::npos) << d;
  EXPECT_LT(gs::mesh::relative_residual(m.system, p), 1e-10);
}

TEST(LinearSolvers, UnknownSolverIsAnError) { EXPECT_THROW(gs::mesh::make_linear_solver("lu"), std::invalid_argument); }

}  // namespace

namespace {

// div grad p = -8 pi^2 sin(2 pi x) sin(2 pi z) on the unit square periodic in x and z: p = sin sin,
// up to the constant that pinning the first cell fixes. Returns the largest error and the system.
double periodic_error(int n, const char* solver, std::vector<double>* pressure = nullptr) {
  using gs::mesh::Staggering;
  gs::mesh::Grid grid{0.0, 0.0, 1.0 / n, n, n, true};
  grid.periodic_z = true;
  gs::mesh::Projection projection(grid);
  gs::mesh::MeshFields f;
  f.fill.assign(grid.cells(), 1.0);
  f.wall_fill.assign(grid.cells(), 0.0);
  for (auto* v : {&f.ux, &f.kx}) v->assign(grid.nodes(Staggering::XFace), 0.0);
  for (auto* v : {&f.uz, &f.kz}) v->assign(grid.nodes(Staggering::ZFace), 0.0);
  f.phix.assign(grid.nodes(Staggering::XFace), 1.0);
  f.phiz.assign(grid.nodes(Staggering::ZFace), 1.0);
  gs::mesh::PoissonSystem system = projection.assemble(std::move(f), 1.0, {1.0, 0.0, 0.01});
  const double k = 2.0 * std::numbers::pi;
  auto exact = [&](int i, int j) {
    return std::sin(k * grid.node_x(Staggering::Centre, i)) * std::sin(k * grid.node_z(Staggering::Centre, j));
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (system.active[grid.cell(i, j)]) system.rhs[grid.cell(i, j)] = 2.0 * k * k * exact(i, j);  // -f
  std::vector<double> p;
  gs::mesh::make_linear_solver(solver, "", true)->solve(system, p);
  double e = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) e = std::max(e, std::abs(p[grid.cell(i, j)] - (exact(i, j) - exact(0, 0))));
  if (pressure) *pressure = p;
  return e;
}

}  // namespace

// A body of fluid without free surface or wall (the Taylor-Green vortex): the first cell is pinned,
// the rest is second-order accurate, and both solvers agree on the doubly periodic mesh.
TEST(PoissonOperator, DoublyPeriodicSolutionConvergesAtSecondOrder) {
  std::vector<double> direct, iterative;
  const double e16 = periodic_error(16, "cholmod"), e32 = periodic_error(32, "cholmod", &direct);
  const double e32_petsc = periodic_error(32, "petsc", &iterative);
  std::printf("doubly periodic Poisson: max error %.3e at 16, %.3e at 32 cells (order %.2f); petsc %.3e\n", e16, e32,
              std::log2(e16 / e32), e32_petsc);
  EXPECT_GT(std::log2(e16 / e32), 1.8);
  double diff = 0.0;
  for (std::size_t c = 0; c < direct.size(); ++c) diff = std::max(diff, std::abs(direct[c] - iterative[c]));
  EXPECT_LT(diff, 1e-8);
}
