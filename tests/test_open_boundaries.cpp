// The porous inflow and the imaginary-wall outflow (boundaries/): particle bookkeeping (no particle
// lost or duplicated, the mass let in and out counted exactly), Eq. (8)'s force against the
// continuum limit of a half-plane of imaginary particles, and the automatic wall height's controller.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <utility>

#include "observers/water_level.hpp"
#include "fixes/imaginary_wall_outflow.hpp"
#include "fixes/porous_inflow.hpp"
#include "wcsph/imaginary_wall_force.hpp"
#include "sim/state.hpp"

namespace {

constexpr double l0 = 0.01, h = 1.2 * l0, rho0 = 1000.0;

gs::SimState make_state(gs::ParticleSet ps, double gz = -9.81) {
  gs::FluidProperties f;
  f.gz = gz;
  gs::SimState s(std::move(ps), gs::Domain{}, f, gs::Discretisation{l0, h}, 0.1);
  return s;
}

double fluid_mass(const gs::ParticleSet& ps) {
  double m = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == gs::Kind::Fluid) m += ps.m[i];
  return m;
}

// Dummies in `layers` columns upstream of X_in = 0, rows of different masses so that a mix-up shows.
gs::ParticleSet inflow_lattice(int layers, int rows, double spacing) {
  gs::ParticleSet ps;
  for (int j = 1; j <= rows; ++j)
    for (int k = 0; k < layers; ++k) {
      ps.add(gs::Kind::Inflow, -(k + 0.5) * spacing, j * spacing, rho0 * spacing * spacing * (1.0 + 0.01 * j), rho0,
             0.75);
      ps.p.back() = 100.0 * j;
    }
  return ps;
}

TEST(PorousInflow, DummiesThatCrossTheInflowLineBecomeFluidAndAreReplacedAtTheThreshold) {
  const double spacing = 0.0115;
  const int layers = 3, rows = 4;
  auto state = make_state(inflow_lattice(layers, rows, spacing));
  gs::PorousInflow inflow({0.0, spacing, layers, 0.4, 0.0});
  inflow.setup(state);
  auto& ps = state.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_DOUBLE_EQ(ps.u[i], 0.4);
  }
  // Move the lattice by just over half a column: the first column crosses X_in.
  const double shift = 0.6 * spacing;
  for (auto& x : ps.x) x += shift;
  const double mass_before = std::accumulate(ps.m.begin(), ps.m.end(), 0.0);
  inflow.before_neighbour_build(state);
  EXPECT_EQ(inflow.particles_in(), static_cast<std::size_t>(rows));
  EXPECT_EQ(ps.count(gs::Kind::Fluid), static_cast<std::size_t>(rows));
  EXPECT_EQ(ps.count(gs::Kind::Inflow), static_cast<std::size_t>(layers * rows));
  EXPECT_NEAR(inflow.mass_in(), fluid_mass(ps), 1e-15);
  // Every replacement enters exactly `layers` spacings behind the particle it replaces, with its
  // elevation, mass and pressure; no two particles share a place.
  std::set<std::pair<long, long>> places;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_TRUE(places.insert({std::lround(ps.x[i] * 1e9), std::lround(ps.z[i] * 1e9)}).second) << "duplicate at " << i;
  }
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    std::size_t twin = ps.size();
    for (std::size_t j = 0; j < ps.size(); ++j)
      if (ps.kind[j] == gs::Kind::Inflow && std::abs(ps.x[j] - (ps.x[i] - layers * spacing)) < 1e-12 &&
          ps.z[j] == ps.z[i])
        twin = j;
    ASSERT_LT(twin, ps.size()) << "no replacement for the particle at z = " << ps.z[i];
    EXPECT_EQ(ps.m[twin], ps.m[i]);
    EXPECT_EQ(ps.p[twin], ps.p[i]);
    EXPECT_DOUBLE_EQ(ps.u[twin], 0.4);
  }
  EXPECT_NEAR(std::accumulate(ps.m.begin(), ps.m.end(), 0.0), mass_before + inflow.mass_in(), 1e-12);
}

TEST(PorousInflow, ReplacementDummiesGetFreshIdsAndConvertedOnesKeepTheirs) {
  const double spacing = 0.0115;
  const int layers = 3, rows = 4;
  auto state = make_state(inflow_lattice(layers, rows, spacing));
  gs::PorousInflow inflow({0.0, spacing, layers, 0.4, 0.0});
  inflow.setup(state);
  auto& ps = state.particles;
  const std::vector<std::uint32_t> ids_before = ps.id;
  const std::uint32_t next_before = ps.next_id;
  for (auto& x : ps.x) x += 0.6 * spacing;  // the first column crosses X_in
  inflow.before_neighbour_build(state);
  ASSERT_EQ(inflow.particles_in(), static_cast<std::size_t>(rows));
  // The particles that were there keep their ids (they are not reordered here); the replacements
  // are appended with the next ids, one each, and none is given twice.
  ASSERT_EQ(ps.size(), ids_before.size() + rows);
  for (std::size_t i = 0; i < ids_before.size(); ++i) EXPECT_EQ(ps.id[i], ids_before[i]);
  for (std::size_t i = ids_before.size(); i < ps.size(); ++i) {
    EXPECT_EQ(ps.kind[i], gs::Kind::Inflow);
    EXPECT_EQ(ps.id[i], next_before + (i - ids_before.size()));
  }
  EXPECT_EQ(ps.next_id, next_before + rows);
  EXPECT_EQ(std::set<std::uint32_t>(ps.id.begin(), ps.id.end()).size(), ps.size());
}

TEST(PorousInflow, VelocityRampsFromRestToTheInflowVelocity) {
  const gs::InflowSpec spec{0.0, 0.01, 3, 0.5, 2.0};
  EXPECT_DOUBLE_EQ(spec.velocity_at(0.0), 0.0);
  EXPECT_DOUBLE_EQ(spec.velocity_at(0.5), 0.125);
  EXPECT_DOUBLE_EQ(spec.velocity_at(2.0), 0.5);
  EXPECT_DOUBLE_EQ(spec.velocity_at(10.0), 0.5);
}

TEST(PorousInflow, FluidPushedBackIntoTheInflowRegionMovesWithTheDummies) {
  auto state = make_state(inflow_lattice(3, 2, 0.01));
  auto& ps = state.particles;
  ps.add(gs::Kind::Fluid, -0.005, 0.013, 0.1, rho0);  // inside the region
  ps.u.back() = -0.3;
  ps.w.back() = 0.2;
  ps.add(gs::Kind::Fluid, -0.05, 0.013, 0.1, rho0);  // beyond the inlet threshold
  gs::PorousInflow inflow({0.0, 0.01, 3, 0.4, 0.0});
  inflow.setup(state);
  EXPECT_DOUBLE_EQ(ps.u[ps.size() - 2], 0.4);
  EXPECT_DOUBLE_EQ(ps.w[ps.size() - 2], 0.0);
  inflow.before_neighbour_build(state);
  EXPECT_EQ(ps.kind.back(), gs::Kind::Removed);
  EXPECT_EQ(inflow.particles_back(), 1u);
  EXPECT_DOUBLE_EQ(inflow.mass_back(), 0.1);
}

TEST(ImaginaryWallOutflow, ParticlesPastTheOutletLeaveAtTheNextNeighbourBuildAndAreCounted) {
  gs::ParticleSet ps;
  for (int i = 0; i < 20; ++i)
    for (int j = 1; j <= 5; ++j) ps.add(gs::Kind::Fluid, (i + 0.5) * l0, j * l0, rho0 * l0 * l0 * (1.0 + i), rho0);
  for (int i = -3; i < 25; ++i) ps.add(gs::Kind::Wall, i * l0, 0.0, rho0 * l0 * l0, rho0);
  auto state = make_state(std::move(ps));
  const double x_out = 0.15;  // the last five columns lie beyond it
  gs::ImaginaryWallOutflow outflow({x_out, 0.0, 0.05, l0, 3, std::nullopt});
  const double before = fluid_mass(state.particles);
  double beyond = 0.0;
  for (std::size_t i = 0; i < state.particles.size(); ++i)
    if (state.particles.kind[i] == gs::Kind::Fluid && state.particles.x[i] > x_out) beyond += state.particles.m[i];
  outflow.before_neighbour_build(state);
  state.neighbours.build(state.particles, state.domain);
  EXPECT_EQ(outflow.particles_out(), 25u);
  EXPECT_DOUBLE_EQ(outflow.mass_out(), beyond);
  EXPECT_EQ(state.particles.count(gs::Kind::Fluid), 75u);
  EXPECT_EQ(state.particles.count(gs::Kind::Removed), 0u);
  EXPECT_EQ(state.particles.size(), 75u + 28u);
  EXPECT_NEAR(fluid_mass(state.particles) + outflow.mass_out(), before, 1e-14 * before);
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    if (state.particles.kind[i] == gs::Kind::Fluid) {
      EXPECT_LE(state.particles.x[i], x_out);
    }
  }
}

// The continuum limit of Eq. (8) for a half-plane of imaginary particles beyond X_out with a uniform
// pressure P_o: sum_o dV_o grad_a W_ao -> x^ L(d), L(d) = integral of W(sqrt(d^2 + s^2)) ds over the
// boundary line, d = X_out - x_a; so a_x = -F_o (P_a + P_o) L(d) / rho_a. The imaginary lattice is
// refined (spacing l0/16, as deep as three layers of l0) so that the sum approaches the integral.
double line_integral(double d) {
  const gs::CubicSpline k(h);
  double sum = 0.0;
  const int n = 20000;
  const double smax = 2.0 * h, ds = 2.0 * smax / n;
  for (int i = 0; i < n; ++i) {
    const double s = -smax + (i + 0.5) * ds;
    sum += k.W(std::sqrt(d * d + s * s)) * ds;
  }
  return sum;
}

struct WallForce {
  double ax, az;
};

// One fluid particle at rest at (X_out - d, z) with pressure p_a before a tall imaginary wall, no gravity
// (so the wall's hydrostatic pressure is zero and only P_a acts).
WallForce wall_force(double d, double p_a, double spacing = l0, int layers = 3, bool relaxing_factor = true) {
  gs::ParticleSet ps;
  const double x_out = 1.0;
  ps.add(gs::Kind::Fluid, x_out - d, 0.5, rho0 * l0 * l0, rho0);
  ps.p.back() = p_a;
  auto state = make_state(std::move(ps), 0.0);
  state.neighbours.build(state.particles, state.domain);
  gs::OutflowSpec spec{x_out, 0.0, 1.0, spacing, layers, std::nullopt};
  spec.relaxing_factor = relaxing_factor ? gs::RelaxingFactor::Linear : gs::RelaxingFactor::None;
  const gs::ImaginaryWallOutflow outflow(spec);
  std::vector<gs::OpenBoundary> boundaries;
  outflow.open_boundaries(state, boundaries);
  double ax = 0.0, az = 0.0;
  gs::wcsph::add_imaginary_wall_force(state, boundaries.at(0), &ax, &az);
  return {ax, az};
}

TEST(ImaginaryWallOutflow, ForceOfEquation8MatchesTheContinuumHalfPlane) {
  const double p_a = 2000.0;
  for (const double d : {0.4 * h, 0.8 * h, 1.2 * h, 1.6 * h}) {
    const WallForce f = wall_force(d, p_a, l0 / 16, 48);
    const double F_o = d / (2.0 * h);
    const double expected = -F_o * p_a * line_integral(d) / rho0;
    EXPECT_NEAR(f.ax, expected, 0.02 * std::abs(expected)) << "d = " << d / h << " h";
    EXPECT_NEAR(f.az, 0.0, 1e-6 * std::abs(expected)) << "a particle mid-height feels no vertical force";
    EXPECT_LT(f.ax, 0.0) << "the wall pushes upstream";
  }
}

// outflow.relaxing_factor = "none": F_o = 1, the continuum half-plane's force in full up to the line.
TEST(ImaginaryWallOutflow, ForceWithoutTheRelaxingFactorIsTheWholeHalfPlane) {
  const double p_a = 2000.0;
  for (const double d : {0.1 * h, 0.4 * h, 1.2 * h}) {
    const WallForce f = wall_force(d, p_a, l0 / 16, 48, false);
    const double expected = -p_a * line_integral(d) / rho0;
    EXPECT_NEAR(f.ax, expected, 0.02 * std::abs(expected)) << "d = " << d / h << " h";
    EXPECT_NEAR(f.ax, wall_force(d, p_a, l0 / 16, 48).ax * 2.0 * h / d, 1e-9 * std::abs(expected));
  }
}

TEST(ImaginaryWallOutflow, ForceFadesToZeroAtTheOutletAndBeyondTwoSmoothingLengths) {
  EXPECT_EQ(wall_force(0.0, 2000.0).ax, 0.0);
  EXPECT_EQ(wall_force(2.0 * h, 2000.0).ax, 0.0);
  EXPECT_EQ(wall_force(2.5 * h, 2000.0).ax, 0.0);
  EXPECT_EQ(wall_force(-0.1 * h, 2000.0).ax, 0.0);  // past the line: leaving
  EXPECT_NEAR(wall_force(0.5 * h, 4000.0).ax, 2.0 * wall_force(0.5 * h, 2000.0).ax, 1e-12);
}

// The automatic wall height (outflow.control = "auto"): every `interval` seconds the wall rises by
// `gain` times the surface's drop from X_l to X_r; it freezes once the drop and the change of depth at
// X_m have stayed under `tolerance` for `settle` adjustments in a row, or at `spin_up`.
// Water at rest on a flat bottom, 0.3 m long: `rows` rows everywhere, one fewer from x = 0.15 m on
// (a step in the surface between X_l and X_r), fixed particles only (nothing moves).
gs::SimState pool(bool step) {
  gs::ParticleSet ps;
  for (int i = 0; i < 30; ++i) {
    const int rows = step && i >= 15 ? 9 : 10;
    for (int j = 1; j <= rows; ++j) ps.add(gs::Kind::Fluid, (i + 0.5) * l0, j * l0, rho0 * l0 * l0, rho0);
  }
  auto state = make_state(std::move(ps));
  state.neighbours.build(state.particles, state.domain);
  return state;
}

gs::OutflowSpec controlled_wall(double spin_up = 100.0) {
  gs::OutflowSpec spec{0.3, 0.0, 0.1, l0, 3, gs::OutflowControl{}};
  spec.control->x_l = 0.05;
  spec.control->x_m = 0.15;
  spec.control->x_r = 0.25;
  spec.control->interval = 1.0;
  spec.control->spin_up = spin_up;
  return spec;
}

// Advances the clock to the next adjustment and lets the wall adjust.
void adjust_at(gs::ImaginaryWallOutflow& wall, gs::SimState& state, double t) {
  state.time = t;
  wall.end_of_step(state);
}

TEST(ImaginaryWallOutflow, AutomaticWallRisesByTheGainTimesTheSurfaceDrop) {
  auto state = pool(true);
  const double drop = gs::water_level(state, 0.05, 0.0) - gs::water_level(state, 0.25, 0.0);
  EXPECT_NEAR(drop, l0, 0.1 * l0) << "the step lowers the surface by about a row";
  gs::ImaginaryWallOutflow wall(controlled_wall());
  adjust_at(wall, state, 0.5);
  EXPECT_EQ(wall.wall_height(), 0.1) << "no adjustment before the first interval";
  adjust_at(wall, state, 1.0);
  EXPECT_NEAR(wall.wall_height(), 0.1 + 0.5 * drop, 1e-12);
  adjust_at(wall, state, 2.0);
  EXPECT_NEAR(wall.wall_height(), 0.1 + 2 * 0.5 * drop, 1e-12);
  EXPECT_FALSE(wall.frozen()) << "a falling surface is not level";
}

TEST(ImaginaryWallOutflow, AutomaticWallFreezesAfterSettleLevelAdjustments) {
  auto state = pool(false);
  gs::ImaginaryWallOutflow wall(controlled_wall());
  // The first adjustment has no earlier depth to compare with; the next `settle` = 3 count.
  for (int k = 1; k <= 3; ++k) {
    adjust_at(wall, state, k);
    EXPECT_FALSE(wall.frozen()) << "adjustment " << k;
  }
  adjust_at(wall, state, 4.0);
  EXPECT_TRUE(wall.frozen());
  EXPECT_TRUE(wall.froze_level());
  EXPECT_EQ(wall.frozen_at(), 4.0);
  EXPECT_NEAR(wall.wall_height(), 0.1, 1e-9) << "a level surface leaves the wall where it is";
  adjust_at(wall, state, 5.0);
  EXPECT_EQ(wall.frozen_at(), 4.0) << "frozen stays frozen";
}

TEST(ImaginaryWallOutflow, AutomaticWallFreezesAtTheEndOfTheSpinUpLevelOrNot) {
  auto state = pool(true);
  gs::ImaginaryWallOutflow wall(controlled_wall(2.5));
  adjust_at(wall, state, 1.0);
  adjust_at(wall, state, 2.0);
  EXPECT_FALSE(wall.frozen());
  adjust_at(wall, state, 3.0);
  EXPECT_TRUE(wall.frozen());
  EXPECT_FALSE(wall.froze_level());
  EXPECT_EQ(wall.frozen_at(), 3.0);
  const double height = wall.wall_height();
  adjust_at(wall, state, 4.0);
  EXPECT_EQ(wall.wall_height(), height) << "no adjustment once frozen";
}

}  // namespace
