// Particle shifting (fixes/particle_shifting.hpp) applied alone, step after step, to a disordered
// lattice moving at a uniform velocity: it orders the particles, keeps the uniform flow exactly
// uniform, does not push particles through the free surface, and does not push them into a wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "fixes/particle_shifting.hpp"
#include "sim/state.hpp"

namespace {

constexpr double l0 = 0.01, h = 1.2 * l0, rho0 = 1000.0, U = 1.0;

// A deterministic jitter in [-1, 1) (an LCG, the same on every platform).
struct Jitter {
  std::uint64_t s = 12345;
  double operator()() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 4503599627370496.0 - 1.0;
  }
};

// nx x nz fluid particles moving at U, jittered by up to `jitter` spacings, their rows `row` spacings
// apart; with `walls`, three rows of wall particles below and an open top (periodic in x only), else
// periodic in x and z.
gs::SimState make_state(int nx, int nz, double jitter, bool walls, double row = 1.0) {
  gs::ParticleSet ps;
  Jitter rnd;
  const int w0 = walls ? -3 : 0;
  for (int j = w0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool wall = j < 0;
      const double dx = wall ? 0.0 : jitter * l0 * rnd(), dz = wall ? 0.0 : jitter * l0 * rnd();
      const double zj = wall ? (j + 0.5) * l0 : (0.5 + j * row) * l0;
      ps.add(wall ? gs::Kind::Wall : gs::Kind::Fluid, (i + 0.5) * l0 + dx, zj + dz, rho0 * l0 * l0, rho0);
      if (!wall) ps.u.back() = U;
    }
  gs::Domain d;
  d.periodic_x = true;
  d.x_max = nx * l0;
  if (!walls) {
    d.periodic_z = true;
    d.z_max = nz * l0;
  }
  gs::SimState s(std::move(ps), d, gs::FluidProperties{}, gs::Discretisation{l0, h}, 0.1);
  s.neighbours.build(s.particles, s.domain);
  return s;
}

// Shifts `steps` times at the time step of CFL 0.125.
void shift(gs::SimState& s, gs::ParticleShifting& fix, int steps) {
  fix.setup(s);
  for (int k = 0; k < steps; ++k) {
    s.time += 0.125 * h / U;
    fix.end_of_step(s);
    gs::rebuild_neighbours_if_needed(s);
  }
}

// RMS of C - 1 over the fluid particles.
double concentration_error(const gs::ParticleShifting& fix, const gs::SimState& s) {
  const auto& c = fix.concentration();
  double e2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] == gs::Kind::Fluid) {
      e2 += (c[i] - 1.0) * (c[i] - 1.0);
      ++n;
    }
  return std::sqrt(e2 / n);
}

double highest_fluid(const gs::SimState& s) {
  double top = -1e30;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] == gs::Kind::Fluid) top = std::max(top, s.particles.z[i]);
  return top;
}

double lowest_fluid(const gs::SimState& s) {
  double low = 1e30;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] == gs::Kind::Fluid) low = std::min(low, s.particles.z[i]);
  return low;
}

}  // namespace

TEST(ParticleShifting, OrdersADisorderedLatticeAndKeepsAUniformFlowUniform) {
  auto s = make_state(30, 30, 0.3, false);
  gs::ParticleShifting fix({gs::ShiftingType::Fickian});
  shift(s, fix, 1);
  const double before = concentration_error(fix, s);
  shift(s, fix, 200);
  const double after = concentration_error(fix, s);
  std::printf("shifting: RMS of C - 1 from %.4f to %.4f\n", before, after);
  EXPECT_LT(after, 0.2 * before);
  EXPECT_EQ(fix.surface_particles(), 0U);
  const auto& ps = s.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_NEAR(ps.u[i], U, 1e-12);
    EXPECT_NEAR(ps.w[i], 0.0, 1e-12);
  }
}

// The optimised shifting keeps the particles next to the surface from being pushed up through it.
TEST(ParticleShifting, OptimisedShiftingKeepsParticlesUnderTheFreeSurface) {
  const int rows = 15;
  const double surface = rows * l0;  // the top row sits half a spacing below
  for (const auto type : {gs::ShiftingType::Optimised, gs::ShiftingType::Fickian}) {
    auto s = make_state(40, rows, 0.2, true);
    gs::ParticleShifting fix({type});
    shift(s, fix, 400);
    const double rise = (highest_fluid(s) - (surface - 0.5 * l0)) / l0;
    std::printf("shifting (%s): the highest particle %.3f l0 above the initial top row, %zu surface particles\n",
                type == gs::ShiftingType::Optimised ? "optimised" : "fickian", rise, fix.surface_particles());
    // The jitter alone lifts the top row by up to 0.2 l0; Lind's treatment lets the particles under
    // the surface row through it (measured 2.1 l0), which shows that the test can tell.
    if (type == gs::ShiftingType::Optimised) {
      EXPECT_LT(rise, 0.3);
    } else {
      EXPECT_GT(rise, 1.0);
    }
  }
}

// A fluid squeezed to rows 0.7 l0 apart over a wall (C about 1.4, as the porous inflow zone's fluid
// gets where it stalls beside the dummies): the shift spreads it out, downwards too, and unguarded it
// carries the bottom rows through the wall. Within 0.75 l0 of a wall particle the part of the shift
// towards the wall is dropped, so the fluid stops short of it.
TEST(ParticleShifting, ShiftingDoesNotPushParticlesIntoAWall) {
  for (const double guard : {0.75, 0.0}) {
    auto s = make_state(40, 15, 0.0, true, 0.7);
    gs::ShiftingSpec spec{gs::ShiftingType::Optimised};
    spec.wall_distance = guard;
    gs::ParticleShifting fix(spec);
    shift(s, fix, 400);
    const double closest = (lowest_fluid(s) + 0.5 * l0) / l0;  // above the wall's top row, at -l0/2
    std::printf("shifting (guard %.2f l0): the lowest particle ends %.3f l0 above the wall's top row\n", guard,
                closest);
    if (guard > 0.0) {
      EXPECT_GT(closest, guard - spec.max_shift);  // the last shift before the guard acts may end inside it
    } else {
      EXPECT_LT(closest, 0.0);  // through the wall's top row: the test can tell
    }
  }
}
