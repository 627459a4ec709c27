// The wall particles under the outlet (wcsph/outlet_wall_pressure.hpp) take the pressure of the fluid
// around them carried down to their depth; the walls out of the outlet's reach keep what Eq. (1) gives.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/state.hpp"
#include "wcsph/outlet_wall_pressure.hpp"

namespace {

constexpr double l0 = 0.01, h = 1.2 * l0, rho0 = 1000.0, g = 9.81, surface = 0.2, x_out = 1.0;

struct Tank {
  gs::SimState state;
  std::vector<double> drho;
};

// Hydrostatic water over three rows of wall particles, from x = 0 to 1.2 m; the walls hold a wrong
// pressure and density rate.
Tank tank() {
  gs::ParticleSet ps;
  for (int i = 0; i < 120; ++i) {
    const double x = (i + 0.5) * l0;
    for (int j = 0; j < 3; ++j) {
      ps.add(gs::Kind::Wall, x, -(j + 0.5) * l0, rho0 * l0 * l0, rho0);
      ps.p.back() = 1e5;
    }
    for (double z = 0.5 * l0; z < surface; z += l0) {
      ps.add(gs::Kind::Fluid, x, z, rho0 * l0 * l0, rho0);
      ps.p.back() = rho0 * g * (surface - z);
    }
  }
  gs::FluidProperties f;
  f.gz = -g;
  Tank t{gs::SimState(std::move(ps), gs::Domain{}, f, gs::Discretisation{l0, h}, 0.1), {}};
  t.state.neighbours.build(t.state.particles, t.state.domain);
  t.drho.assign(t.state.particles.size(), 7.0);
  return t;
}

gs::OpenBoundary outlet() {
  gs::OpenBoundary b;
  b.kind = gs::OpenBoundaryKind::HydrostaticPressure;
  b.line = x_out;
  return b;
}

TEST(OutletWallPressure, WallsWithinReachOfTheLineTakeTheFluidsHydrostaticPressure) {
  Tank t = tank();
  const gs::wcsph::EquationOfState eos{20.0, rho0};
  gs::wcsph::set_outlet_wall_pressure(t.state, outlet(), eos, t.drho.data());
  const auto& ps = t.state.particles;
  int reached = 0, kept = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Wall) continue;
    if (ps.x[i] + 2.0 * h > x_out) {
      ++reached;
      EXPECT_EQ(t.drho[i], 0.0);
      if (0.5 * l0 - ps.z[i] >= 2.0 * h) {  // no fluid within its support: it keeps its pressure
        EXPECT_EQ(ps.p[i], 1e5);
        continue;
      }
      const double expected = rho0 * g * (surface - ps.z[i]);  // exact: the fluid's pressure is linear in z
      EXPECT_NEAR(ps.p[i], expected, 1e-9 * expected) << "x = " << ps.x[i] << ", z = " << ps.z[i];
      EXPECT_DOUBLE_EQ(ps.rho[i], eos.density(ps.p[i]));
    } else {
      ++kept;
      EXPECT_EQ(ps.p[i], 1e5);
      EXPECT_EQ(t.drho[i], 7.0);
    }
  }
  EXPECT_EQ(reached, 3 * 22);  // the 22 columns from x = X_out - 2h to the tank's end at 1.2 m
  EXPECT_GT(kept, 0);
}

}  // namespace
