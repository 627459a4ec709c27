// Properties of the projection on the mesh (mesh/projection.hpp), from fields set on the mesh.
#include <gtest/gtest.h>

#include <random>

#include "mesh/linear_solver.hpp"
#include "mesh/projection.hpp"

namespace {

using gs::mesh::CellType;
using gs::mesh::Grid;
using gs::mesh::MeshFields;
using gs::mesh::Staggering;

constexpr double g = 9.81, rho = 1000.0, dt = 0.01;

// A closed tank of 20 x 16 cells of 1 cm: wall cells at the sides and the bottom, fluid up to row
// `top` (surface on the top face of that row), air above.
struct Tank {
  Grid grid{0.0, 0.0, 0.01, 20, 16, false};
  int top = 10;
  MeshFields fields() const {
    MeshFields f;
    f.fill.assign(grid.cells(), 0.0);
    f.wall_fill.assign(grid.cells(), 0.0);
    for (int k = 0; k < grid.nz; ++k)
      for (int i = 0; i < grid.nx; ++i) {
        const bool wall = i == 0 || i == grid.nx - 1 || k == 0;
        (wall ? f.wall_fill : f.fill)[grid.cell(i, k)] = wall || k <= top ? 1.0 : 0.0;
      }
    for (const Staggering s : {Staggering::XFace, Staggering::ZFace}) {
      const std::size_t n = grid.nodes(s);
      auto& u = s == Staggering::XFace ? f.ux : f.uz;
      auto& phi = s == Staggering::XFace ? f.phix : f.phiz;
      auto& k = s == Staggering::XFace ? f.kx : f.kz;
      u.assign(n, 0.0);
      phi.assign(n, 1.0);
      k.assign(n, 0.0);
    }
    return f;
  }
};

TEST(Projection, CorrectedFluxIsDivergenceFree) {
  Tank t;
  MeshFields f = t.fields();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  for (double& u : f.ux) u = d(rng);
  for (double& w : f.uz) w = d(rng);
  gs::mesh::Projection proj(t.grid);
  const auto& system = proj.assemble(f, dt, {rho, 0.0, 0.01});
  std::vector<double> p;
  gs::mesh::make_linear_solver("cholmod")->solve(system, p);
  proj.set_pressure(p);
  double largest = 0.0;
  int fluid = 0;
  for (int k = 0; k < t.grid.nz; ++k)
    for (int i = 0; i < t.grid.nx; ++i)
      if (proj.types()[t.grid.cell(i, k)] == CellType::Fluid) {
        largest = std::max(largest, std::abs(proj.corrected_divergence(i, k)));
        ++fluid;
      }
  EXPECT_EQ(fluid, 18 * 10);
  // The predicted flux has divergences of order 0.5 / 0.01 = 50 1/s.
  EXPECT_LT(largest, 1e-9);
}

// From rest, w* = -g dt everywhere: one projection gives rho g d at the cell centres (the solution is
// linear, which the wall's Neumann face and the ghost-fluid surface reproduce exactly) and rho g at
// the bottom wall face.
TEST(Projection, StillWaterIsHydrostaticInOneStep) {
  Tank t;
  MeshFields f = t.fields();
  for (double& w : f.uz) w = -g * dt;
  gs::mesh::Projection proj(t.grid);
  const auto& system = proj.assemble(f, dt, {rho, 0.0, 0.01});
  std::vector<double> p;
  gs::mesh::make_linear_solver("cholmod")->solve(system, p);
  proj.set_pressure(p);
  const double surface = (t.top + 1) * t.grid.dx;
  for (int k = 1; k <= t.top; ++k)
    for (int i = 1; i < t.grid.nx - 1; ++i) {
      const double z = t.grid.node_z(Staggering::Centre, k);
      ASSERT_NEAR(p[t.grid.cell(i, k)], rho * g * (surface - z), 1e-9 * rho * g * surface) << i << ", " << k;
    }
  EXPECT_NEAR(proj.grad_z(0.1, 0.0105), -rho * g, 1e-9 * rho * g);
}

TEST(Projection, SmallGapsInsideTheFluidAreNotFreeSurfaces) {
  Tank t;
  MeshFields f = t.fields();
  f.fill[t.grid.cell(10, 5)] = 0.1;  // one empty cell in the water
  for (int k = 2; k <= 3; ++k)       // and an entrapped pocket of 6 cells
    for (int i = 3; i <= 5; ++i) f.fill[t.grid.cell(i, k)] = 0.0;
  gs::mesh::Projection proj(t.grid);
  proj.assemble(f, dt, {rho, 0.0, 0.01});
  EXPECT_EQ(proj.types()[t.grid.cell(10, 5)], CellType::Fluid);
  EXPECT_EQ(proj.types()[t.grid.cell(4, 2)], CellType::Air);
  EXPECT_EQ(proj.types()[t.grid.cell(10, t.top + 1)], CellType::Air);
}

TEST(Projection, ParticlesStayOutOfWallCells) {
  Tank t;
  gs::mesh::Projection proj(t.grid);
  proj.assemble(t.fields(), dt, {rho, 0.0, 0.01});
  // From inside the fluid into the bottom wall (its face at z = 0.01) and the left wall (x = 0.01).
  double x = 0.005, z = 0.004, u = -0.5, w = -0.6;
  proj.keep_out_of_walls(0.012, 0.0105, x, z, u, w);
  EXPECT_GT(x, 0.01);
  EXPECT_LT(x, 0.0101);
  EXPECT_GT(z, 0.01);
  EXPECT_LT(z, 0.0101);
  EXPECT_EQ(u, 0.0);
  EXPECT_EQ(w, 0.0);
  // A move that stays in the fluid is left alone.
  double x2 = 0.05, z2 = 0.05, u2 = 1.0, w2 = 1.0;
  proj.keep_out_of_walls(0.04, 0.04, x2, z2, u2, w2);
  EXPECT_EQ(x2, 0.05);
  EXPECT_EQ(u2, 1.0);
}

// Open boundaries that supply a hydrostatic pressure (the open channel's inflow and imaginary wall):
// with the fluid's own surface on both, still water stays hydrostatic in the fluid between them; with a
// lower surface downstream, the pressure at the open faces is the open cells' and the flow is driven
// downstream across both.
TEST(Projection, OpenRegionsImposeTheirHydrostaticPressure) {
  Tank t;
  MeshFields f = t.fields();
  for (double& w : f.uz) w = -g * dt;
  const double surface = (t.top + 1) * t.grid.dx, x_in = 0.04, x_out = 0.16;
  gs::mesh::Projection proj(t.grid);
  const std::vector<gs::mesh::OpenRegion> level{{-1.0, x_in, surface, rho * g, std::nullopt},
                                                {x_out, 1.0, surface, rho * g, std::nullopt}};
  proj.set_open_regions(level);
  const auto& system = proj.assemble(f, dt, {rho, 0.0, 0.01});
  std::vector<double> p;
  gs::mesh::make_linear_solver("cholmod")->solve(system, p);
  proj.set_pressure(p);
  EXPECT_EQ(proj.types()[t.grid.cell(2, 5)], CellType::Open);
  EXPECT_EQ(proj.types()[t.grid.cell(2, t.top + 2)], CellType::Air);
  EXPECT_EQ(proj.types()[t.grid.cell(0, 5)], CellType::Solid);
  for (int k = 1; k <= t.top; ++k)
    for (int i = 4; i < 16; ++i) {
      const double z = t.grid.node_z(Staggering::Centre, k);
      ASSERT_NEAR(p[t.grid.cell(i, k)], rho * g * (surface - z), 1e-9 * rho * g * surface) << i << ", " << k;
      EXPECT_NEAR(proj.pressure(t.grid.node_x(Staggering::Centre, i), z), rho * g * (surface - z),
                  1e-9 * rho * g * surface);
    }
  // A lower wall downstream: the pressure falls towards it and pushes the water that way.
  const std::vector<gs::mesh::OpenRegion> lower_wall{{-1.0, x_in, surface, rho * g, std::nullopt},
                                                     {x_out, 1.0, surface - 0.03, rho * g, std::nullopt}};
  proj.set_open_regions(lower_wall);
  const auto& lower = proj.assemble(f, dt, {rho, 0.0, 0.01});
  gs::mesh::make_linear_solver("cholmod")->solve(lower, p);
  proj.set_pressure(p);
  for (int k = 1; k <= t.top - 4; ++k)
    for (int i = 5; i < 15; ++i) {
      EXPECT_LT(proj.grad_x(t.grid.node_x(Staggering::XFace, i), t.grid.node_z(Staggering::Centre, k)), 0.0)
          << i << ", " << k;
    }
}

// An inlet region lets its velocity through its faces with the fluid: the corrected flux is
// divergence-free with the inflow's flux entering, and the face velocity at the inlet is the inflow's.
TEST(Projection, InletRegionLetsItsFluxInAndKeepsTheFlowDivergenceFree) {
  Tank t;
  MeshFields f = t.fields();
  for (double& w : f.uz) w = -g * dt;
  const double surface = (t.top + 1) * t.grid.dx, u_in = 0.3;
  gs::mesh::Projection proj(t.grid);
  const std::vector<gs::mesh::OpenRegion> regions{{-1.0, 0.04, surface, rho * g, u_in},
                                                  {0.16, 1.0, surface, rho * g, std::nullopt}};
  proj.set_open_regions(regions);
  const auto& system = proj.assemble(f, dt, {rho, 0.0, 0.01});
  std::vector<double> p;
  gs::mesh::make_linear_solver("cholmod")->solve(system, p);
  proj.set_pressure(p);
  EXPECT_EQ(proj.types()[t.grid.cell(2, 5)], CellType::Inlet);
  double largest = 0.0;
  for (int k = 1; k <= t.top; ++k)
    for (int i = 4; i < 16; ++i) largest = std::max(largest, std::abs(proj.corrected_divergence(i, k)));
  EXPECT_LT(largest, 1e-9);
  // The fluid accelerates from rest towards the inflow's speed: u = u* - dt/rho grad p at the inlet face.
  const std::size_t face = t.grid.node(Staggering::XFace, 4, 5);
  EXPECT_NEAR(
      f.ux[face] - dt / rho * proj.grad_x(t.grid.node_x(Staggering::XFace, 4), t.grid.node_z(Staggering::Centre, 5)),
      u_in, 0.05 * u_in);
}

}  // namespace
