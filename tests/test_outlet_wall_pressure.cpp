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

// Hydrostatic water of porosity phi over three rows of wall particles, from x = 0 to 1.2 m; the walls
// hold a wrong pressure and density rate. With phi < 1 the fluid's smoothing length is h / sqrt(phi).
Tank tank(double phi = 1.0) {
  gs::ParticleSet ps;
  for (int i = 0; i < 120; ++i) {
    const double x = (i + 0.5) * l0;
    for (int j = 0; j < 3; ++j) {
      ps.add(gs::Kind::Wall, x, -(j + 0.5) * l0, rho0 * l0 * l0, rho0);
      ps.p.back() = 1e5;
    }
    for (double z = 0.5 * l0; z < surface; z += l0) {
      ps.add(gs::Kind::Fluid, x, z, rho0 * phi * l0 * l0, rho0, phi);
      ps.p.back() = rho0 * g * (surface - z);
    }
  }
  gs::FluidProperties f;
  f.gz = -g;
  Tank t{gs::SimState(std::move(ps), gs::Domain{}, f, gs::Discretisation{l0, h}, 0.1), {}};
  if (phi < 1.0) t.state.neighbours.scale_smoothing_with_porosity(1.0 / std::sqrt(phi));
  t.state.neighbours.build(t.state.particles, t.state.domain);
  t.drho.assign(t.state.particles.size(), 7.0);
  return t;
}

gs::OpenBoundary outlet(gs::RelaxingFactor f_o = gs::RelaxingFactor::Linear) {
  gs::OpenBoundary b;
  b.kind = gs::OpenBoundaryKind::HydrostaticPressure;
  b.relaxing_factor = f_o;
  b.line = x_out;
  return b;
}

// Applies the outlet's wall pressure to the tank of porosity phi and checks every wall particle: those
// within `reach` of X_out take the fluid's hydrostatic pressure (if fluid lies within their pairs'
// support, 2h (1 + 1/sqrt(phi)) / 2) and lose their density rate; the others keep both. Returns how many
// were reached.
int check_walls(double phi, gs::RelaxingFactor f_o, double reach) {
  const double pair_support = 2.0 * h * 0.5 * (1.0 + 1.0 / std::sqrt(phi));
  Tank t = tank(phi);
  const gs::wcsph::EquationOfState eos{20.0, rho0};
  gs::wcsph::set_outlet_wall_pressure(t.state, outlet(f_o), eos, t.drho.data());
  const auto& ps = t.state.particles;
  int reached = 0, kept = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Wall) continue;
    if (ps.x[i] + reach > x_out) {
      ++reached;
      EXPECT_EQ(t.drho[i], 0.0);
      if (0.5 * l0 - ps.z[i] >= pair_support) {  // no fluid within its support: it keeps its pressure
        EXPECT_EQ(ps.p[i], 1e5);
        continue;
      }
      const double expected = rho0 * g * (surface - ps.z[i]);  // exact: the fluid's pressure is linear in z
      EXPECT_NEAR(ps.p[i], expected, 1e-9 * expected) << "x = " << ps.x[i] << ", z = " << ps.z[i];
      EXPECT_DOUBLE_EQ(ps.rho[i], eos.density(ps.p[i]));
    } else {
      ++kept;
      EXPECT_EQ(ps.p[i], 1e5) << "x = " << ps.x[i] << ", z = " << ps.z[i];
      EXPECT_EQ(t.drho[i], 7.0);
    }
  }
  EXPECT_GT(kept, 0);
  return reached;
}

TEST(OutletWallPressure, WallsWithinReachOfTheLineTakeTheFluidsHydrostaticPressure) {
  // The 22 columns from x = X_out - 2h to the tank's end at 1.2 m.
  EXPECT_EQ(check_walls(1.0, gs::RelaxingFactor::Linear, 2.0 * h), 3 * 22);
}

TEST(OutletWallPressure, UnderFoOneTheReachIsTheWidestPairSupportWithPorousFluid) {
  // phi = 0.25, the fluid's scale 2: a wall's pairs reach 1.5 x 2h = 0.036 m, 24 columns.
  EXPECT_EQ(check_walls(0.25, gs::RelaxingFactor::None, 1.5 * 2.0 * h), 3 * 24);
}

TEST(OutletWallPressure, UnderTheLinearFoTheReachIsTheWallsOwnSupport) {
  EXPECT_EQ(check_walls(0.25, gs::RelaxingFactor::Linear, 2.0 * h), 3 * 22);
}

}  // namespace
