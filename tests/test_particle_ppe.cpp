// The particle pressure Poisson equation of the incompressible scheme (isph/particle_ppe.hpp):
// its sources against the analytic divergence of a smooth velocity field, its Laplacians against the
// analytic Laplacian, the two solver libraries on one system, the hydrostatic pressure of a tank at
// rest, of still water over a porous bed and of still water between the open channel's inflow and
// imaginary wall from a single solve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "fixes/imaginary_wall_outflow.hpp"
#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "config/case_file.hpp"
#include "isph/particle_ppe.hpp"
#include "isph/sparse_solve.hpp"
#include "sim/state.hpp"
#include "closures/porosity_update.hpp"

namespace {

constexpr double l0 = 0.01, h = 1.2 * l0, rho0 = 1000.0;
constexpr int N = 40;  // particles a side
constexpr double L = N * l0;

struct Jitter {  // deterministic, in [-1, 1)
  std::uint64_t s = 2024;
  double operator()() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 4503599627370496.0 - 1.0;
  }
};

// An N x N block of fluid particles, jittered by up to `jitter` spacings, open on all sides.
gs::SimState block(double jitter) {
  gs::ParticleSet ps;
  Jitter rnd;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i)
      ps.add(gs::Kind::Fluid, (i + 0.5 + jitter * rnd()) * l0, (j + 0.5 + jitter * rnd()) * l0, rho0 * l0 * l0, rho0);
  gs::Domain d;
  d.x_min = -L;
  d.x_max = 2 * L;
  gs::SimState s(std::move(ps), d, gs::FluidProperties{}, gs::Discretisation{l0, h}, 0.1);
  s.neighbours.build(s.particles, s.domain);
  return s;
}

// Particles at least 4 spacings from the block's edges (full supports).
bool interior(const gs::SimState& s, std::size_t i) {
  const double m = 4 * l0;
  return s.particles.x[i] > m && s.particles.x[i] < L - m && s.particles.z[i] > m && s.particles.z[i] < L - m;
}

constexpr double k = 2 * std::numbers::pi / L, U = 1.0;
double u_of(double x, double z) { return U * std::sin(k * x) * std::cos(k * z) + U * x * z / (L * L); }
double w_of(double x, double z) { return 0.5 * U * std::cos(k * x) * std::sin(k * z) + U * z * z / (L * L); }
double div_of(double x, double z) {
  return 1.5 * U * k * std::cos(k * x) * std::cos(k * z) + U * z / (L * L) + 2.0 * U * z / (L * L);
}

// RMS error of the PPE's divergence over the interior, over the RMS of the analytic one.
double divergence_error(const gs::SimState& s, bool higher_order) {
  const auto& ps = s.particles;
  std::vector<double> us(ps.size()), ws(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    us[i] = u_of(ps.x[i], ps.z[i]);
    ws[i] = w_of(ps.x[i], ps.z[i]);
  }
  gs::isph::PpeOptions o;
  o.higher_order_source = higher_order;
  gs::isph::ParticlePpe ppe(o);
  ppe.assemble(s, us, ws, {}, 1e-3);  // the source does not depend on the Laplacian options
  double e2 = 0.0, d2 = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!interior(s, i)) continue;
    const double exact = div_of(ps.x[i], ps.z[i]);
    e2 += (ppe.divergence()[i] - exact) * (ppe.divergence()[i] - exact);
    d2 += exact * exact;
  }
  return std::sqrt(e2 / d2);
}

}  // namespace

TEST(ParticlePpe, HigherOrderSourceReproducesDivergenceBetterThanStandard) {
  for (const double jitter : {0.0, 0.1, 0.2}) {
    const gs::SimState s = block(jitter);
    const double standard = divergence_error(s, false), higher = divergence_error(s, true);
    std::printf("divergence of a smooth field, jitter %.1f l0: RMS error standard %.3e, higher-order %.3e\n", jitter,
                standard, higher);
    if (jitter > 0.0) {
      EXPECT_LT(higher, 0.5 * standard);
    }
    EXPECT_LT(higher, 0.05);
  }
}

namespace {

constexpr double P0 = 1000.0;
double p_of(double x, double z) { return P0 * (std::sin(k * x) * std::cos(k * z) + (x * x + 2 * z * z) / (L * L)); }
double lap_of(double x, double z) { return P0 * (-2 * k * k * std::sin(k * x) * std::cos(k * z) + 6.0 / (L * L)); }

// linear: with the correction that makes it exact for linear fields (its geometry from assemble()).
double laplacian_error(const gs::SimState& s, bool higher_order, bool linear) {
  const auto& ps = s.particles;
  std::vector<double> f(ps.size()), out(ps.size()), zero(ps.size(), 0.0);
  for (std::size_t i = 0; i < ps.size(); ++i) f[i] = p_of(ps.x[i], ps.z[i]);
  gs::isph::PpeOptions o;
  o.higher_order_laplacian = higher_order;
  o.linear_laplacian = linear;
  gs::isph::ParticlePpe ppe(o);
  ppe.assemble(s, zero, zero, {}, 1e-3);
  ppe.laplacian(s, f, out);
  double e2 = 0.0, d2 = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!interior(s, i)) continue;
    const double exact = lap_of(ps.x[i], ps.z[i]);
    e2 += (out[i] - exact) * (out[i] - exact);
    d2 += exact * exact;
  }
  return std::sqrt(e2 / d2);
}

}  // namespace

TEST(ParticlePpe, LaplaciansOfSmoothFieldAgainstAnalytic) {
  for (const double jitter : {0.0, 0.1, 0.2}) {
    const gs::SimState s = block(jitter);
    const double standard = laplacian_error(s, false, false), higher = laplacian_error(s, true, false);
    const double standard_lin = laplacian_error(s, false, true), higher_lin = laplacian_error(s, true, true);
    std::printf(
        "Laplacian of a smooth field, jitter %.1f l0: RMS error standard %.3e, higher-order %.3e; corrected "
        "for linear fields: standard %.3e, higher-order %.3e\n",
        jitter, standard, higher, standard_lin, higher_lin);
    // On the lattice the standard form is the closer; on disordered particles both lose consistency,
    // the higher-order one less (the figures: docs/verification.md).
    if (jitter == 0.0) {
      EXPECT_LT(standard, higher);
      EXPECT_LT(higher, 0.05);
    } else {
      EXPECT_LT(higher, 0.8 * standard);
      EXPECT_LT(higher, 0.7);
    }
  }
}

namespace {

// cases/still_water.toml at l0 = 10 mm with the particle PPE, set up (not run).
gs::CaseSetup still_water(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> o{"numerics.scheme=\"isph\"", "numerics.particle_spacing=0.01",
                             "isph.pressure_equation=\"particle\""};
  o.insert(o.end(), extra.begin(), extra.end());
  const auto c =
      gs::config::CaseFile::load(std::string(GRAVELSPH_SOURCE_DIR) + "/cases/still_water.toml", gs::case_schema(), o);
  gs::CaseSetup setup = gs::set_up(c);
  setup.state->neighbours.build(setup.state->particles, setup.state->domain);
  return setup;
}

// The uniform channel over bed B1 (cases/b1_q90_uniform.toml) at l0 = 10 mm, with the particle PPE.
gs::CaseSetup over_bed_b1(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> o{"numerics.scheme=\"isph\"", "numerics.particle_spacing=0.01",
                             "isph.pressure_equation=\"particle\""};
  o.insert(o.end(), extra.begin(), extra.end());
  return gs::set_up(gs::config::CaseFile::load(std::string(GRAVELSPH_SOURCE_DIR) + "/cases/b1_q90_uniform.toml",
                                               gs::case_schema(), o));
}

}  // namespace

// A tank at rest: every particle's predicted velocity is dt g, so D = 0 and the walls alone set the
// pressure, which must be rho g (z_s - z) below the surface particles' level z_s.
TEST(ParticlePpe, TankAtRestGivesHydrostaticPressureInOneSolve) {
  gs::CaseSetup setup = still_water();
  gs::SimState& s = *setup.state;
  const auto& ps = s.particles;
  const double dt = 1e-3;
  std::vector<double> us(ps.size(), dt * s.fluid.gx), ws(ps.size(), dt * s.fluid.gz);
  gs::isph::ParticlePpe ppe;
  const auto& sys = ppe.assemble(s, us, ws, {}, dt);
  std::vector<double> x(sys.n, 0.0), p(ps.size());
  auto solver = gs::isph::make_sparse_solver("cholmod");
  const auto report = solver->solve(sys, x);
  ppe.scatter(s, x, p);
  double zs = 0.0, top = -1e9;
  std::size_t ns = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == gs::Kind::Fluid) top = std::max(top, ps.z[i]);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ppe.on_surface(i)) {
      zs += ps.z[i];
      ++ns;
    }
  zs /= static_cast<double>(ns);
  double worst = 0.0, sum2 = 0.0;
  std::size_t nf = 0;
  const double g = 9.81;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    const double hydro = rho0 * g * (zs - ps.z[i]);
    sum2 += (p[i] - hydro) * (p[i] - hydro);
    ++nf;
    if (zs - ps.z[i] > 1.5 * l0) worst = std::max(worst, std::abs(p[i] / hydro - 1.0));
  }
  const double rms = std::sqrt(sum2 / nf) / (rho0 * g * zs);
  std::printf(
      "tank at rest, one solve: %zu surface particles at z_s = %.4f m (top row %.4f m), residual %.1e, "
      "RMS of p - rho g (z_s - z) over rho g z_s %.2e, worst below 1.5 l0 %.2e\n",
      ns, zs, top, report.residual, rms, worst);
  EXPECT_NEAR(zs, top, 1e-9);  // the top row, and only it, is the surface
  EXPECT_LT(report.residual, 1e-9);
  // Exact with the Laplacian corrected for linear fields (the default); without it the second row is
  // high, which lifts the surface in a run.
  EXPECT_LT(rms, 1e-9);
  EXPECT_LT(worst, 1e-9);
  gs::isph::PpeOptions plain;
  plain.linear_laplacian = false;
  gs::isph::ParticlePpe uncorrected(plain);
  const auto& sys2 = uncorrected.assemble(s, us, ws, {}, dt);
  std::vector<double> x2(sys2.n, 0.0), p2(ps.size());
  solver->solve(sys2, x2);
  uncorrected.scatter(s, x2, p2);
  double worst2 = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == gs::Kind::Fluid && zs - ps.z[i] > 0.5 * l0)
      worst2 = std::max(worst2, std::abs(p2[i] / (rho0 * g * (zs - ps.z[i])) - 1.0));
  std::printf("without the linear correction: worst |p / (rho g (z_s - z)) - 1| below l0/2 %.3f %%\n", 100 * worst2);
  EXPECT_GT(worst2, 0.03);
}

// UMFPACK and PETSc on one system of a disturbed tank (jittered particles, a smooth predicted velocity).
TEST(ParticlePpe, SolversGiveTheSamePressure) {
  for (const bool higher : {false, true}) {
    gs::CaseSetup setup = still_water();
    gs::SimState& s = *setup.state;
    auto& ps = s.particles;
    Jitter rnd;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == gs::Kind::Fluid) {
        ps.x[i] += 0.1 * l0 * rnd();
        ps.z[i] += 0.1 * l0 * rnd();
      }
    s.neighbours.build(ps, s.domain);
    const double dt = 1e-3;
    std::vector<double> us(ps.size()), ws(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const bool wall = ps.kind[i] == gs::Kind::Wall;
      us[i] = wall ? 0.0 : 0.1 * u_of(ps.x[i], ps.z[i]);
      ws[i] = (wall ? 0.0 : 0.1 * w_of(ps.x[i], ps.z[i])) + dt * s.fluid.gz;
    }
    gs::isph::PpeOptions o;
    o.higher_order_source = o.higher_order_laplacian = o.error_compensation = higher;
    gs::isph::ParticlePpe ppe(o);
    const auto& sys = ppe.assemble(s, us, ws, {}, dt);
    std::vector<double> a(sys.n, 0.0), b(sys.n, 0.0);
    const auto ra = gs::isph::make_sparse_solver("cholmod")->solve(sys, a);
    const auto rb = gs::isph::make_sparse_solver("petsc")->solve(sys, b);
    double diff = 0.0, pmax = 0.0;
    for (int r = 0; r < sys.n; ++r) {
      diff = std::max(diff, std::abs(a[r] - b[r]));
      pmax = std::max(pmax, std::abs(a[r]));
    }
    std::printf(
        "%s operators, %d unknowns: UMFPACK residual %.1e, PETSc residual %.1e in %d iterations, largest "
        "difference %.2e of %.3g Pa\n",
        higher ? "higher-order" : "standard", sys.n, ra.residual, rb.residual, rb.iterations, diff, pmax);
    EXPECT_LT(ra.residual, 1e-10);
    EXPECT_LT(rb.residual, 1e-9);
    EXPECT_LT(diff, 1e-7 * pmax);
  }
}

// One solve of still water with u^n = 0, whose predicted velocity is dt g / (1 + dt K): the hydrostatic
// field below the surface particles' mean level z_s must solve div(c grad p) = (rho0 / dt) div(phi u*),
// and its correction must leave the water at rest.
struct AtRest {
  double phi_min = 1.0, zs = 0.0, residual = 0.0;
  std::size_t surface = 0, plain_rows = 0;
  double worst = 0.0;  // largest |p - rho g (z_s - z)| / (rho g z_s) of a fluid particle
  double speed = 0.0;  // largest speed after the correction
};

AtRest solve_at_rest(gs::SimState& s, double dt) {
  auto& ps = s.particles;
  std::vector<double> drag(ps.size(), 0.0);  // clear water: none
  if (s.porous) gs::update_porosity_and_drag(s.particles, *s.porous, drag);
  const double g = 9.81;
  std::vector<double> us(ps.size()), ws(ps.size());
  AtRest r;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const bool fluid = ps.kind[i] == gs::Kind::Fluid, dummy = ps.kind[i] == gs::Kind::Inflow;
    const double d = fluid ? 1.0 + dt * drag[i] : 1.0;
    us[i] = dummy ? 0.0 : dt * s.fluid.gx / d;  // a dummy at rest; the PPE adds the dt g its pressure holds up
    ws[i] = dummy ? 0.0 : dt * s.fluid.gz / d;
    if (fluid) r.phi_min = std::min(r.phi_min, ps.phi[i]);
  }
  std::vector<gs::OpenBoundary> open;  // the imaginary wall of an outflow, if the state has one
  s.fixes.open_boundaries(s, open);
  const gs::ImaginaryLattice* wall = nullptr;
  for (const auto& b : open)
    if (b.is(gs::OpenBoundaryKind::HydrostaticPressure)) wall = &b.lattice;
  gs::isph::ParticlePpe ppe;
  const auto& sys = ppe.assemble(s, us, ws, drag, dt, wall);
  std::vector<double> x(sys.n, 0.0), p(ps.p);
  r.residual = gs::isph::make_sparse_solver("cholmod")->solve(sys, x).residual;
  ppe.scatter(s, x, p);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ppe.on_surface(i)) {
      r.zs += ps.z[i];
      ++r.surface;
    }
  r.zs /= static_cast<double>(r.surface);
  r.plain_rows = ppe.plain_rows();
  std::vector<double> gx(ps.size()), gz(ps.size());
  ppe.gradient(s, p, gx, gz);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    r.worst = std::max(r.worst, std::abs(p[i] - rho0 * g * (r.zs - ps.z[i])) / (rho0 * g * r.zs));
    const double k = dt / (rho0 * (1.0 + dt * drag[i]));
    r.speed = std::max(r.speed, std::hypot(us[i] - k * gx[i], ws[i] - k * gz[i]));
  }
  return r;
}

// Still water over bed B1 (cases/b1_q90_uniform.toml without its slope, l0 = 10 mm): porosity from
// 0.22 in the bed to 1, per-particle smoothing lengths, Ergun's drag.
TEST(ParticlePpe, StillWaterOverAPorousBedStaysAtRest) {
  gs::CaseSetup setup = over_bed_b1({"fluid.bed_slope=0"});
  gs::SimState& s = *setup.state;
  s.neighbours.build(s.particles, s.domain);
  const double dt = 1e-4, g = 9.81;
  const AtRest r = solve_at_rest(s, dt);
  std::printf(
      "still water over bed B1, one solve: porosity down to %.3f, %zu surface particles at z_s = %.4f m, "
      "%zu plain rows, residual %.1e; largest |p - rho g (z_s - z)| / (rho g z_s) %.1e, largest speed after "
      "the correction %.1e m/s (dt |g| = %.1e)\n",
      r.phi_min, r.surface, r.zs, r.plain_rows, r.residual, r.worst, r.speed, dt * g);
  ASSERT_LT(r.phi_min, 0.3);  // the bed is in the system
  EXPECT_EQ(r.plain_rows, 0u);
  EXPECT_LT(r.residual, 1e-9);
  EXPECT_LT(r.worst, 1e-8);
  EXPECT_LT(r.speed, 1e-8 * dt * g);
}

// Still water in a channel of 40 x 20 lattice particles over a bottom wall, between three columns of
// inflow dummies holding rho g (z_s - z) and the imaginary wall standing up to the top row z_s: both
// boundaries are Dirichlet data on the hydrostatic field, which must then solve the system. In clear
// water, and with the water and the dummies in a uniform porous medium of the inflow region's porosity
// 0.75 with Ergun's drag (grains of 20 mm). (The open channel of cases/b1_q90.toml has no flat surface
// to test this on: its inflow region's lattice has rows of its own.)
TEST(ParticlePpe, StillWaterBetweenInflowDummiesAndTheImaginaryWallStaysAtRest) {
  constexpr int nx = 40, nz = 20, layers = 3;
  const double g = 9.81, top = (nz - 0.5) * l0;
  for (const double phi : {1.0, 0.75}) {
    const double m = rho0 * phi * l0 * l0;  // bulk volume l0^2
    gs::ParticleSet ps;
    for (int j = 0; j < nz; ++j) {
      for (int i = 0; i < nx; ++i) ps.add(gs::Kind::Fluid, (i + 0.5) * l0, (j + 0.5) * l0, m, rho0, phi);
      for (int i = 0; i < layers; ++i) {
        ps.add(gs::Kind::Inflow, -(i + 0.5) * l0, (j + 0.5) * l0, m, rho0, phi);
        ps.p.back() = rho0 * g * (top - (j + 0.5) * l0);
      }
    }
    for (int j = 0; j < layers; ++j)
      for (int i = -layers; i < nx + layers; ++i)
        ps.add(gs::Kind::Wall, (i + 0.5) * l0, -(j + 0.5) * l0, rho0 * l0 * l0, rho0);
    gs::Domain d;
    d.x_min = -10 * l0;
    d.x_max = (nx + 10) * l0;
    gs::SimState s(std::move(ps), d, gs::FluidProperties{}, gs::Discretisation{l0, h}, 0.1);
    if (phi < 1.0) {
      gs::DragLaw drag;
      drag.d_s = 0.02;
      s.porous = gs::PorousMedium::uniform(phi, drag);
    }
    gs::OutflowSpec out;
    out.x_out = nx * l0;
    out.z_b = 0.0;
    out.wall_height = top;
    out.spacing = l0;
    s.fixes.add(std::make_unique<gs::ImaginaryWallOutflow>(out));
    s.neighbours.build(s.particles, s.domain);
    const double dt = 1e-4;
    const AtRest r = solve_at_rest(s, dt);
    std::printf(
        "still water between inflow dummies and the imaginary wall, porosity %.2f, one solve: %zu surface "
        "particles at z_s = %.4f m (top row %.4f m), %zu plain rows, residual %.1e; largest |p - rho g (z_s - z)| "
        "/ (rho g z_s) %.1e, largest speed after the correction %.1e m/s (dt |g| = %.1e)\n",
        phi, r.surface, r.zs, top, r.plain_rows, r.residual, r.worst, r.speed, dt * g);
    EXPECT_EQ(r.surface, static_cast<std::size_t>(nx));  // the top row, and only it
    EXPECT_NEAR(r.zs, top, 1e-12);
    EXPECT_LT(r.residual, 1e-9);
    EXPECT_LT(r.worst, 1e-8);
    EXPECT_LT(r.speed, 1e-8 * dt * g);
  }
}

// A uniform flow along the layers of bed B1, on rows shifted against each other as a shear flow leaves
// them: the divergence of phi u must vanish in the porosity transition however the rows sit. (The flux
// form sum_b V_b (phi_b u_b - phi_a u_a) . grad W gives (phi_b - phi_a) U / l0 there.)
TEST(ParticlePpe, UniformFlowAlongTheLayersHasNoDivergenceOnShiftedRows) {
  gs::CaseSetup setup = over_bed_b1();
  gs::SimState& s = *setup.state;
  auto& ps = s.particles;
  Jitter rnd;
  std::vector<double> row_z, row_shift;
  for (std::size_t i = 0; i < ps.size(); ++i) {  // one random shift per row of fluid particles
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    std::size_t r = 0;
    while (r < row_z.size() && std::abs(row_z[r] - ps.z[i]) > 1e-9) ++r;
    if (r == row_z.size()) {
      row_z.push_back(ps.z[i]);
      row_shift.push_back(0.5 * (rnd() + 1.0) * 0.02);
    }
    ps.x[i] = s.domain.wrap_x(ps.x[i] + row_shift[r]);
  }
  s.neighbours.build(s.particles, s.domain);
  std::vector<double> drag;
  gs::update_porosity_and_drag(s.particles, *s.porous, drag);
  const double U = 0.3, dt = 1e-3;
  std::vector<double> us(ps.size()), ws(ps.size(), 0.0);
  for (std::size_t i = 0; i < ps.size(); ++i) us[i] = ps.kind[i] == gs::Kind::Fluid ? U : 0.0;
  for (const bool higher : {false, true}) {
    gs::isph::PpeOptions o;
    o.higher_order_source = higher;
    gs::isph::ParticlePpe ppe(o);
    ppe.assemble(s, us, ws, drag, dt);
    double worst = 0.0, phi_lo = 1.0, phi_hi = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      // out of the bottom wall's reach (bed particles reach 2 x 2.13 h) and below the surface
      if (ps.kind[i] != gs::Kind::Fluid || ps.z[i] < 0.04 || ps.z[i] > 0.17) continue;
      worst = std::max(worst, std::abs(ppe.divergence()[i]));
      phi_lo = std::min(phi_lo, ps.phi[i]);
      phi_hi = std::max(phi_hi, ps.phi[i]);
      ++n;
    }
    std::printf(
        "uniform flow of %.1f m/s along bed B1 on shifted rows, %s source: %zu particles with porosity "
        "%.2f to %.2f, largest |D| %.1e 1/s (U / l0 = %.0f 1/s)\n",
        U, higher ? "higher-order" : "standard", n, phi_lo, phi_hi, worst, U / 0.01);
    ASSERT_LT(phi_lo, 0.4);  // the transition is in the check
    EXPECT_LT(worst, 1e-10 * U / 0.01);
  }
}
