// Pair terms of Eqs. (1)-(2), the equation of state, the time-step rule and the Shepard filter.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <type_traits>

#include "equations/shepard.hpp"
#include "equations/sph_terms.hpp"
#include "jittered_lattice.hpp"
#include "sim/state.hpp"
#include "wcsph/equation_of_state.hpp"
#include "wcsph/hydrostatic_split.hpp"
#include "wcsph/rates.hpp"

namespace {

constexpr double l0 = 0.01, h = 1.2 * l0, rho0 = 1000.0;

// A lattice block of fluid, perturbed by `jitter` (fraction of l0), with velocity and pressure fields.
gs::ParticleSet lattice(int nx, int nz, double jitter, unsigned seed) {
  return gs::testing::jittered_lattice(nx, nz, l0, rho0, jitter, seed);
}

struct RatesResult {
  std::vector<double> drho, ax, az;
};
// One sweep of a rates group over a built list; `configure` sets the group's options before it runs.
template <class Group = gs::wcsph::Rates<>>
RatesResult sweep(const gs::NeighbourList& nl, const gs::ParticleSet& ps, const gs::Domain& d, double mu = 0.0,
                  const std::type_identity_t<std::function<void(Group&)>>& configure = {}) {
  const std::size_t n = ps.size();
  RatesResult r{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  Group group{ps, r.drho.data(), r.ax.data(), r.az.data(), mu, 0.01 * h * h};
  if (configure) configure(group);
  gs::for_each_pair(nl, ps, d, gs::CubicSpline(h), group);
  return r;
}

RatesResult rates(gs::ParticleSet& ps, double mu) {
  gs::NeighbourList nl(2 * h, 0.0);
  nl.build(ps, gs::Domain{});
  return sweep(nl, ps, gs::Domain{}, mu);
}

bool interior(const gs::ParticleSet& ps, std::size_t i, int nx, int nz) {
  return ps.x[i] > 4 * l0 && ps.x[i] < (nx - 4) * l0 && ps.z[i] > 4 * l0 && ps.z[i] < (nz - 4) * l0;
}

}  // namespace

TEST(EquationOfState, LinearInDensityAndInvertible) {
  const gs::wcsph::EquationOfState eos{20.0, 1000.0};
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1010.0), 400.0 * 10.0);
  EXPECT_NEAR(eos.density(eos.pressure(1003.7)), 1003.7, 1e-9);
}

TEST(TimeStepRule, TakesTheSmallestOfTheThreeLimits) {
  const gs::TimeStepRule rule{0.125, 0.125, 0.25, 1.0};
  // CFL limit: 0.125 * 0.01 / 10 = 1.25e-4.
  EXPECT_DOUBLE_EQ(rule.dt(0.01, 10.0, 1e-6, 9.81), 0.125 * 0.01 / 10.0);
  // Viscous limit: 0.125 * 1e-4 / 1e-3 = 1.25e-2 beats CFL 0.125.
  EXPECT_DOUBLE_EQ(rule.dt(0.01, 0.01, 1e-3, 1e-9), 0.125 * 0.01 * 0.01 / 1e-3);
  // Force limit: 0.25 sqrt(0.01/100) = 2.5e-3.
  EXPECT_DOUBLE_EQ(rule.dt(0.01, 0.01, 1e-9, 100.0), 0.25 * std::sqrt(0.01 / 100.0));
}

TEST(PairTerms, PressureAndViscosityConserveMomentum) {
  auto ps = lattice(12, 12, 0.2, 11);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.u[i] = g(rng);
    ps.w[i] = g(rng);
    ps.p[i] = 1000.0 * g(rng);
    ps.rho[i] = rho0 * (1.0 + 0.01 * g(rng));
  }
  const auto r = rates(ps, 0.1);
  double fx = 0.0, fz = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    fx += ps.m[i] * r.ax[i];
    fz += ps.m[i] * r.az[i];
    scale += ps.m[i] * std::hypot(r.ax[i], r.az[i]);
  }
  EXPECT_LT(std::abs(fx), 1e-12 * scale);
  EXPECT_LT(std::abs(fz), 1e-12 * scale);
}

// Where porosity differs, Eq. (2)'s pressure term pushes the pair one way (the skeleton's P grad phi).
// The vertical form keeps that push vertical: the streamwise momentum of the fluid is then conserved
// exactly, and every vertical rate is the one of Eq. (2) as printed.
TEST(PairTerms, VerticalSkeletonForceConservesStreamwiseMomentumAndKeepsVerticalRates) {
  auto ps = lattice(12, 12, 0.2, 21);
  std::mt19937_64 rng(22);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> porosity(0.22, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.p[i] = 2000.0 + 500.0 * g(rng);
    ps.rho[i] = rho0 * (1.0 + 0.01 * g(rng));
    ps.phi[i] = porosity(rng);
  }
  gs::NeighbourList nl(2 * h, 0.0);
  nl.build(ps, gs::Domain{});
  const auto eq2 = sweep<gs::wcsph::Rates<gs::Turbulence::Laminar, gs::SkeletonForce::AsPrinted>>(nl, ps, gs::Domain{});
  const auto vertical = sweep<gs::wcsph::Rates<gs::Turbulence::Laminar, gs::SkeletonForce::Vertical>>(nl, ps, gs::Domain{});
  double fx_eq2 = 0.0, fx_v = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    fx_eq2 += ps.m[i] * eq2.ax[i];
    fx_v += ps.m[i] * vertical.ax[i];
    scale += ps.m[i] * std::abs(eq2.ax[i]);
    EXPECT_NEAR(vertical.az[i], eq2.az[i], 1e-9 * std::abs(eq2.az[i]));
  }
  EXPECT_GT(std::abs(fx_eq2), 1e-3 * scale);  // Eq. (2) as printed does not conserve it here
  EXPECT_LT(std::abs(fx_v), 1e-12 * scale);
}

TEST(PairTerms, HydrostaticPressureGradientBalancesGravity) {
  const int nx = 20, nz = 20;
  auto ps = lattice(nx, nz, 0.0, 0);
  const double g = 9.81, H = nz * l0;
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = rho0 * g * (H - ps.z[i]);
  const auto r = rates(ps, 0.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!interior(ps, i, nx, nz)) continue;
    EXPECT_NEAR(r.az[i], g, 0.02 * g);  // the lattice error of the kernel sum
    EXPECT_NEAR(r.ax[i], 0.0, 1e-9);
  }
}

// With the smoothing length scaled as h/sqrt(phi), a porous lattice of spacing l0/sqrt(phi) has the
// neighbourhood of a clear-water one: the hydrostatic gradient is as accurate as at phi = 1.
TEST(PairTerms, ScaledSmoothingKeepsTheHydrostaticBalanceOfAPorousLattice) {
  const int nx = 20, nz = 20;
  const double phi = 0.22, s = l0 / std::sqrt(phi), g = 9.81, H = nz * s;
  gs::ParticleSet ps;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) {
      ps.add(gs::Kind::Fluid, (i + 0.5) * s, (j + 0.5) * s, rho0 * phi * s * s, rho0, phi);
      ps.p.back() = rho0 * g * (H - ps.z.back());
    }
  auto run = [&](bool scaled) {
    gs::NeighbourList nl(2 * h, 0.0);
    if (scaled) nl.scale_smoothing_with_porosity(1.0 / std::sqrt(phi));
    gs::ParticleSet copy = ps;
    nl.build(copy, gs::Domain{});
    const auto az = sweep(nl, copy, gs::Domain{}).az;
    double worst = 0.0;
    for (std::size_t i = 0; i < copy.size(); ++i) {
      const double x = copy.x[i], z = copy.z[i];
      if (x > 4 * s && x < (nx - 4) * s && z > 4 * s && z < (nz - 4) * s)
        worst = std::max(worst, std::abs(az[i] - g) / g);
    }
    return worst;
  };
  EXPECT_LT(run(true), 0.02);  // as on the clear-water lattice (HydrostaticPressureGradientBalancesGravity)
  EXPECT_GT(run(false), 0.1);  // four neighbours at h = 1.2 l0: far off
}

// The density diffusion of delta-SPH is delta h c0 times the Laplacian of the density: on a lattice at
// rest with rho = rho0 (1 + A cos(k x)), d rho/dt = -delta h c0 k^2 rho0 A cos(k x).
TEST(PairTerms, DensityDiffusionGivesDeltaHC0TimesTheLaplacian) {
  const int nx = 40, nz = 12;
  auto ps = lattice(nx, nz, 0.0, 0);
  const double A = 1e-3, k = 2.0 * std::numbers::pi / (nx * l0), delta = 0.1, c0 = 20.0;
  for (std::size_t i = 0; i < ps.size(); ++i) ps.rho[i] = rho0 * (1.0 + A * std::cos(k * ps.x[i]));
  gs::NeighbourList nl(2 * h, 0.0);
  const gs::Domain periodic{true, 0.0, nx * l0};
  nl.build(ps, periodic);
  using WithDiffusion = gs::wcsph::Rates<gs::Turbulence::Laminar, gs::SkeletonForce::AsPrinted, gs::KernelGradient::Plain,
                                         gs::PressureGradient::Symmetric, gs::DensityDiffusion::Delta>;
  const auto drho =
      sweep<WithDiffusion>(nl, ps, periodic, 0.0, [&](WithDiffusion& group) { group.delta_h_c0 = delta * h * c0; })
          .drho;
  const double amplitude = delta * h * c0 * k * k * rho0 * A;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.z[i] < 4 * l0 || ps.z[i] > (nz - 4) * l0) continue;
    EXPECT_NEAR(drho[i], -amplitude * std::cos(k * ps.x[i]), 0.03 * amplitude);
  }
}

// The hydrostatic split replaces p_h in the pair terms by its gradient as a body force. On a hydrostatic
// lattice the vertical rates must then balance gravity everywhere, across the split's ramp too (a kink
// at the level would leave a force dipole of about 0.3 g).
TEST(PairTerms, HydrostaticSplitKeepsTheVerticalRatesAcrossItsLevel) {
  const int nx = 20, nz = 40;
  auto ps = lattice(nx, nz, 0.0, 0);
  const double g = 9.81, H = nz * l0;
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = rho0 * g * (H - ps.z[i]);
  const gs::wcsph::HydrostaticSplit split{0.5 * H, gs::wcsph::HydrostaticSplit::ramp_width(h), rho0 * g};
  gs::NeighbourList nl(2 * h, 0.0);
  const gs::Domain periodic{true, 0.0, nx * l0};
  nl.build(ps, periodic);  // reorders the particles
  std::vector<double> p_pair(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) p_pair[i] = ps.p[i] - split.pressure(ps.z[i]);
  const auto az = sweep(nl, ps, periodic).az;
  const auto az_split =
      sweep(nl, ps, periodic, 0.0, [&](gs::wcsph::Rates<>& group) { group.pressure = p_pair.data(); }).az;
  int near_level = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.z[i] < 4 * l0 || ps.z[i] > (nz - 4) * l0) continue;
    const double a = az_split[i] + split.lift(ps.z[i]) / ps.rho[i];
    // Within 3 % of g across the ramp (its curvature meets the lattice error of the kernel sums), and
    // no worse than the unsplit sums (0.9 % off here) away from it.
    EXPECT_NEAR(a, g, 0.03 * g) << "z = " << ps.z[i];
    if (std::abs(ps.z[i] - split.level + 0.5 * split.width) > split.width) {
      EXPECT_LE(std::abs(a - g), std::abs(az[i] - g) + 1e-9) << "z = " << ps.z[i];
    }
    near_level += std::abs(ps.z[i] - split.level) < l0;
  }
  EXPECT_GT(near_level, 0);
}

TEST(PairTerms, ContinuityGivesMinusRhoDivergence) {
  // u = (s x, s z): div u = 2 s, so d rho/dt = -2 s rho.
  const int nx = 20, nz = 20;
  auto ps = lattice(nx, nz, 0.0, 0);
  const double s = 0.5;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.u[i] = s * ps.x[i];
    ps.w[i] = s * ps.z[i];
  }
  const auto r = rates(ps, 0.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (interior(ps, i, nx, nz)) {
      EXPECT_NEAR(r.drho[i], -2.0 * s * rho0, 0.02 * 2.0 * s * rho0);
    }
  }
}

TEST(PairTerms, LaminarViscosityGivesNuLaplacian) {
  // u = z^2: nu d2u/dz2 = 2 nu (Morris et al. 1997 form is exact for quadratic fields on a lattice to a few per cent).
  const int nx = 20, nz = 20;
  auto ps = lattice(nx, nz, 0.0, 0);
  const double nu = 1e-3;
  for (std::size_t i = 0; i < ps.size(); ++i) ps.u[i] = ps.z[i] * ps.z[i];
  const auto r = rates(ps, rho0 * nu);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (interior(ps, i, nx, nz)) {
      EXPECT_NEAR(r.ax[i], 2.0 * nu, 0.05 * 2.0 * nu);
    }
  }
}

TEST(PairTerms, StressTermGivesMinusStressDivergenceOverRho) {
  // The paper's sign convention: tau is rho <u'w'>, entering Eq. (2) with a minus sign.
  // tau_xz = c z gives du/dt = -(1/rho) d tau_xz/dz = -c/rho.
  const int nx = 20, nz = 20;
  auto ps = lattice(nx, nz, 0.0, 0);
  gs::NeighbourList nl(2 * h, 0.0);
  nl.build(ps, gs::Domain{});
  const double c = 3.0;
  const gs::CubicSpline k(h);
  for (std::size_t a = 0; a < ps.size(); ++a) {
    if (!interior(ps, a, nx, nz)) continue;
    double fx = 0.0, fz = 0.0;
    for (std::size_t b = 0; b < ps.size(); ++b) {
      const double dx = ps.x[a] - ps.x[b], dz = ps.z[a] - ps.z[b], r2 = dx * dx + dz * dz;
      if (b == a || r2 >= 4 * h * h) continue;
      const gs::Pair pr{
          static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), dx, dz, r2, k.F(std::sqrt(r2)), 0.0};
      const auto A = gs::load_side(ps, pr.a), B = gs::load_side(ps, pr.b);
      const auto s =
          gs::stress_term(A, B, {0.0, c * ps.z[a], 0.0}, {0.0, c * ps.z[b], 0.0}, pr, gs::pair_factors(A, B, pr, 0.0));
      fx += s.xa;
      fz += s.za;
    }
    EXPECT_NEAR(fx, -c / rho0, 0.02 * c / rho0);
    EXPECT_NEAR(fz, 0.0, 1e-9);
  }
}

TEST(ShepardFilter, KeepsUniformDensityAndSmoothsNoise) {
  auto ps = lattice(16, 16, 0.0, 0);
  std::mt19937_64 rng(21);
  std::normal_distribution<double> g;
  for (auto& r : ps.rho) r = rho0 * (1.0 + 0.01 * g(rng));
  auto spread = [](const std::vector<double>& v) {
    double mean = 0.0, var = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) var += (x - mean) * (x - mean);
    return std::sqrt(var / static_cast<double>(v.size()));
  };
  const double before = spread(ps.rho);
  gs::NeighbourList nl(2 * h, 0.0);
  nl.build(ps, gs::Domain{});
  gs::ShepardFilter f;
  f.apply(nl, ps, gs::Domain{}, gs::CubicSpline(h));
  EXPECT_LT(spread(ps.rho), 0.5 * before);

  for (auto& r : ps.rho) r = 1012.5;  // a uniform density stays exactly what it was, even at the edges
  f.apply(nl, ps, gs::Domain{}, gs::CubicSpline(h));
  for (double r : ps.rho) EXPECT_NEAR(r, 1012.5, 1e-9);
}
