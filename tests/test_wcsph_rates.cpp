// The WCSPH rates sweep (half pair list, each pair once, shares to both particles) against a direct
// evaluation of Eqs. (1) and (2) written as sums over all neighbours of each particle, with porosity,
// density, pressure and velocity all varying; and its independence of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "sim/step_driver.hpp"
#include "wcsph/rates.hpp"
#include "wcsph/wcsph_scheme.hpp"

namespace {

constexpr double l0 = 0.01, h = 1.2 * l0, mu = 0.05, eta2 = 0.01 * h * h;

gs::ParticleSet disordered(int nx, int nz, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25 * l0, 0.25 * l0), phi(0.2, 1.0), g(-1.0, 1.0);
  gs::ParticleSet ps;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) {
      const auto kind = j < 2 ? gs::Kind::Wall : gs::Kind::Fluid;
      ps.add(kind, (i + 0.5) * l0 + jitter(rng), (j + 0.5) * l0 + jitter(rng), 1000.0 * l0 * l0 * (1 + 0.1 * g(rng)),
             1000.0 * (1 + 0.01 * g(rng)), phi(rng));
      ps.u.back() = g(rng);
      ps.w.back() = g(rng);
      ps.p.back() = 1000.0 * g(rng);
    }
  return ps;
}

struct Rates {
  std::vector<double> drho, ax, az;
  std::vector<gs::VelocityGradient> grad;
};

// A smooth stress field in the paper's sign convention, per particle.
std::vector<gs::Stress> stress_field(const gs::ParticleSet& ps) {
  std::vector<gs::Stress> t(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    t[i] = {1e4 * (3.0 * ps.x[i] - ps.z[i]), 1e5 * ps.z[i] * ps.z[i], 1e4 * (0.5 - ps.x[i] * ps.z[i])};
  return t;
}

template <gs::Turbulence T = gs::Turbulence::Laminar>
Rates sweep(gs::ParticleSet& ps, const gs::Domain& d) {
  gs::NeighbourList nl(2 * h, 0.1);
  nl.build(ps, d);
  const std::size_t n = ps.size();
  Rates r{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
          std::vector<gs::VelocityGradient>(n, gs::VelocityGradient{0, 0, 0, 0})};
  const auto tau = stress_field(ps);
  gs::wcsph::Rates<T> group{ps, r.drho.data(), r.ax.data(), r.az.data(), mu, eta2, tau.data(), r.grad.data()};
  gs::for_each_pair(nl, ps, d, gs::CubicSpline(h), group);
  return r;
}

// Eqs. (1) and (2) for particle a, summed over every other particle b within the support.
Rates direct(const gs::ParticleSet& ps, const gs::Domain& d, bool with_stress = false) {
  const gs::CubicSpline k(h);
  const auto tau = stress_field(ps);
  const std::size_t n = ps.size();
  Rates r{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
          std::vector<gs::VelocityGradient>(n, gs::VelocityGradient{0, 0, 0, 0})};
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b || (ps.kind[a] == gs::Kind::Wall && ps.kind[b] == gs::Kind::Wall)) continue;
      const double dx = d.wrap_dx(ps.x[a] - ps.x[b]), dz = ps.z[a] - ps.z[b], r2 = dx * dx + dz * dz;
      if (r2 >= 4 * h * h) continue;
      const double F = k.F(std::sqrt(r2)), gx = F * dx, gz = F * dz;
      const double pa = ps.phi[a], pb = ps.phi[b], ra = ps.rho[a], rb = ps.rho[b], mb = ps.m[b];
      const double fu = pa * ps.u[a] - pb * ps.u[b], fw = pa * ps.w[a] - pb * ps.w[b];
      r.drho[a] += mb / (pa * pb) * (fu * gx + fw * gz);
      const double pr = mb / pb * (ps.p[a] + ps.p[b]) / (ra * rb);
      r.ax[a] -= pr * gx;
      r.az[a] -= pr * gz;
      const double vis = mu * mb / (pa * pb) * (dx * gx + dz * gz) / (r2 + eta2) / (ra * rb);
      r.ax[a] += vis * ((pa - pb) * (ps.u[a] - ps.u[b]) + 2 * fu);
      r.az[a] += vis * ((pa - pb) * (ps.w[a] - ps.w[b]) + 2 * fw);
      const double vb = mb / (rb * pb), du = ps.u[b] - ps.u[a], dw = ps.w[b] - ps.w[a];
      r.grad[a].dudx += vb * du * gx;
      r.grad[a].dudz += vb * du * gz;
      r.grad[a].dwdx += vb * dw * gx;
      r.grad[a].dwdz += vb * dw * gz;
      if (!with_stress) continue;
      const auto& ta = tau[a];
      const auto& tb = tau[b];
      const double sxx = pa * ta.xx + pb * tb.xx, sxz = pa * ta.xz + pb * tb.xz, szz = pa * ta.zz + pb * tb.zz;
      r.ax[a] -= mb / pb * (gx * sxx + gz * sxz) / (ra * rb);
      r.az[a] -= mb / pb * (gx * sxz + gz * szz) / (ra * rb);
    }
  return r;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    diff = std::max(diff, std::abs(a[i] - b[i]));
  }
  return diff / scale;
}

}  // namespace

TEST(WcsphRates, HalfListSweepEqualsDirectSumsWithPorosity) {
  for (const gs::Domain d : {gs::Domain{}, gs::Domain{true, 0.0, 30 * l0}}) {
    auto ps = disordered(30, 12, 5);
    const Rates s = sweep(ps, d);
    const Rates ref = direct(ps, d);
    EXPECT_LT(max_relative_difference(s.drho, ref.drho), 1e-12);
    EXPECT_LT(max_relative_difference(s.ax, ref.ax), 1e-12);
    EXPECT_LT(max_relative_difference(s.az, ref.az), 1e-12);
  }
}

TEST(WcsphRates, StressSlotEqualsDirectSums) {
  auto ps = disordered(30, 12, 6);
  const Rates s = sweep<gs::Turbulence::SubParticleStress>(ps, gs::Domain{});
  const Rates ref = direct(ps, gs::Domain{}, true);
  const Rates without = direct(ps, gs::Domain{}, false);
  EXPECT_LT(max_relative_difference(s.ax, ref.ax), 1e-12);
  EXPECT_LT(max_relative_difference(s.az, ref.az), 1e-12);
  EXPECT_GT(max_relative_difference(without.ax, ref.ax), 1e-3) << "the stress field must matter in this test";
  auto component = [](const std::vector<gs::VelocityGradient>& g, double gs::VelocityGradient::*c) {
    std::vector<double> v;
    for (const auto& x : g) v.push_back(x.*c);
    return v;
  };
  for (auto c : {&gs::VelocityGradient::dudx, &gs::VelocityGradient::dudz, &gs::VelocityGradient::dwdx,
                 &gs::VelocityGradient::dwdz})
    EXPECT_LT(max_relative_difference(component(s.grad, c), component(ref.grad, c)), 1e-12);
}

// On a regular lattice the summed gradient of a linear field is the field's gradient, to the lattice
// error of the kernel sum (-sum V F dx^2 = 0.991 for the cubic spline at h = 1.2 l0).
TEST(WcsphRates, VelocityGradientOfALinearFieldOnALattice) {
  gs::ParticleSet ps;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      ps.add(gs::Kind::Fluid, i * l0, j * l0, 1000.0 * l0 * l0, 1000.0);
      ps.u.back() = 3.0 * ps.z.back() + 0.5 * ps.x.back();
      ps.w.back() = -0.5 * ps.z.back();
    }
  const Rates r = sweep<gs::Turbulence::SubParticleStress>(ps, gs::Domain{});
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.x[i] < 4 * l0 || ps.x[i] > 15 * l0 || ps.z[i] < 4 * l0 || ps.z[i] > 15 * l0) continue;
    EXPECT_NEAR(r.grad[i].dudz, 3.0, 0.01 * 3.0);
    EXPECT_NEAR(r.grad[i].dudx, 0.5, 0.01 * 0.5);
    EXPECT_NEAR(r.grad[i].dwdz, -0.5, 0.01 * 0.5);
    EXPECT_NEAR(r.grad[i].dwdx, 0.0, 1e-9);
  }
}

TEST(WcsphRates, SameNumbersForAnyThreadCount) {
  const gs::Domain d{true, 0.0, 200 * l0};
  auto ps1 = disordered(200, 20, 8);
  auto ps2 = ps1;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const Rates one = sweep(ps1, d);
  omp_set_num_threads(2);
  const Rates two = sweep(ps2, d);
  omp_set_num_threads(saved);
  gs::NeighbourList nl(2 * h, 0.1);
  nl.build(ps1, d);
  ASSERT_GE(nl.block_begin().size(), 5u) << "the test needs several blocks";
  EXPECT_EQ(one.drho, two.drho);
  EXPECT_EQ(one.ax, two.ax);
  EXPECT_EQ(one.az, two.az);
}

// The scheme's default parameters with the speed of sound c0.
gs::wcsph::Parameters c0_of(double c0) {
  gs::wcsph::Parameters p;
  p.c0 = c0;
  return p;
}

// A lone particle in free fall: the predictor-corrector is exact for constant acceleration.
TEST(WcsphScheme, LoneParticleFallsExactly) {
  gs::ParticleSet ps;
  ps.add(gs::Kind::Fluid, 0.0, 0.0, 1.0, 1000.0);
  gs::FluidProperties fluid;
  gs::SimState s(std::move(ps), gs::Domain{}, fluid, gs::Discretisation{l0, h, gs::KernelType::CubicSpline}, 0.1);
  gs::wcsph::WcsphScheme scheme(c0_of(10.0));
  gs::StepDriver driver(scheme);
  driver.initialise(s);
  for (int i = 0; i < 200; ++i) driver.step(s);
  const double t = s.time;
  EXPECT_NEAR(s.particles.w[0], fluid.gz * t, 1e-12);
  EXPECT_NEAR(s.particles.z[0], 0.5 * fluid.gz * t * t, 1e-12);
  EXPECT_EQ(s.particles.x[0], 0.0);
}

// Rates start from the body force preset by the last integration loop; a neighbour-list rebuild that
// reorders the particles must not leave gravity on the wrong ones. A fluid particle among walls keeps
// falling exactly through rebuilds (skin 0: a rebuild every step) that move it in the array.
TEST(WcsphScheme, BodyForceFollowsParticlesThroughReordering) {
  gs::ParticleSet ps;
  for (int i = 0; i < 40; ++i) ps.add(gs::Kind::Wall, (i % 20) * l0, -(i / 20) * l0 - 1.0, 1.0, 1000.0);
  ps.add(gs::Kind::Fluid, 0.0, 0.0, 1.0, 1000.0);
  ps.u.back() = 2.0;  // it crosses cell columns of walls, so sorting moves it in the arrays
  gs::FluidProperties fluid;
  gs::SimState s(std::move(ps), gs::Domain{}, fluid, gs::Discretisation{l0, h, gs::KernelType::CubicSpline}, 0.0);
  gs::wcsph::WcsphScheme scheme(c0_of(10.0));
  gs::StepDriver driver(scheme);
  driver.initialise(s);
  std::size_t moved = 0, last = s.particles.size() - 1;
  for (int i = 0; i < 300; ++i) {
    // The predictor's rates of the lone fluid particle are gravity alone (the corrector's would hide a
    // wrong preset: its final update uses only the rates at the half step).
    EXPECT_NEAR(driver.step(s).max_accel, fluid.g_magnitude(), 1e-12) << "step " << i;
    std::size_t k = 0;
    while (s.particles.kind[k] != gs::Kind::Fluid) ++k;
    moved += k != last;
    last = k;
  }
  ASSERT_GT(moved, 0u) << "the fluid particle must change place in the arrays during the test";
  const double t = s.time;
  EXPECT_NEAR(s.particles.z[last], 0.5 * fluid.gz * t * t, 1e-12);
  EXPECT_NEAR(s.particles.x[last], 2.0 * t, 1e-12);
}
