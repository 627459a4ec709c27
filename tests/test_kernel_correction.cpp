// The corrected kernel gradient (Khayyer, Gotoh & Shao 2008) and the terms that use it: the correction
// matrix, the closure's velocity gradient, the viscous term and the WCSPH consistent pressure gradient.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "equations/corrected_terms.hpp"
#include "equations/kernel_correction.hpp"
#include "jittered_lattice.hpp"
#include "kernel/kernel.hpp"
#include "wcsph/rates.hpp"

namespace {

constexpr double l0 = 0.01, h = 1.2 * l0, rho0 = 1000.0, g = 9.81;
constexpr int nx = 20, nz = 20;

// A block of fluid on the lattice ((i + 1/2) l0, (j + 1/2) l0), each coordinate moved by up to jitter l0.
gs::ParticleSet block(double jitter, unsigned seed) {
  return gs::testing::jittered_lattice(nx, nz, l0, rho0, jitter, seed);
}

// Far enough from the block's edges for a full kernel support.
bool interior(const gs::ParticleSet& ps, std::size_t i) {
  const double m = 2.0 * h + 0.5 * l0;
  return ps.x[i] > m && ps.x[i] < nx * l0 - m && ps.z[i] > m && ps.z[i] < nz * l0 - m;
}

struct Built {
  gs::ParticleSet ps;
  gs::NeighbourList nl{2 * h, 0.0};
  gs::KernelCorrection correction;
  Built(gs::ParticleSet p, gs::KernelCorrection c = gs::KernelCorrection{}) : ps(std::move(p)), correction(c) {
    nl.build(ps, gs::Domain{});
    correction.compute(nl, ps, gs::Domain{}, gs::CubicSpline(h));
  }
};

// Sums the closure's velocity gradient, corrected or not, over all pairs.
template <bool Corrected>
struct GradientSums {
  static constexpr bool needs_W = false;
  const gs::ParticleSet& ps;
  gs::CorrectionView L;
  gs::VelocityGradient* grad;
  struct Acc {
    gs::Side A;
    gs::VelocityGradient g;
  };
  Acc begin(std::uint32_t a) const { return {gs::load_side(ps, a), {0, 0, 0, 0}}; }
  void interact(Acc& acc, const gs::Pair& pr) {
    const gs::Side B = gs::load_side(ps, pr.b);
    if constexpr (Corrected)
      gs::add_velocity_gradient(acc.A, B, gs::corrected_gradients(pr, L.at(pr.a), L.at(pr.b)), acc.g, grad[pr.b]);
    else
      gs::add_velocity_gradient(acc.A, B, pr, acc.g, grad[pr.b]);
  }
  void finish(std::uint32_t a, const Acc& acc) { gs::add_to(grad[a], acc.g); }
};

template <bool Corrected>
std::vector<gs::VelocityGradient> velocity_gradient(const Built& s) {
  std::vector<gs::VelocityGradient> grad(s.ps.size(), gs::VelocityGradient{0, 0, 0, 0});
  GradientSums<Corrected> sums{s.ps, s.correction.view(), grad.data()};
  gs::for_each_pair(s.nl, s.ps, gs::Domain{}, gs::CubicSpline(h), sums);
  return grad;
}

template <class Group>
std::vector<double> vertical_rates(const Built& s, double mu = 0.0) {
  const std::size_t n = s.ps.size();
  std::vector<double> drho(n), ax(n), az(n);
  Group group{s.ps, drho.data(), ax.data(), az.data(), mu, 0.01 * h * h};
  group.correction = s.correction.view();
  gs::for_each_pair(s.nl, s.ps, gs::Domain{}, gs::CubicSpline(h), group);
  return az;
}

bool is_identity(const gs::CorrectionMatrix& m) { return m.xx == 1.0 && m.xz == 0.0 && m.zz == 1.0; }

using Symmetric = gs::wcsph::Rates<>;
using Consistent = gs::wcsph::Rates<gs::Turbulence::Laminar, gs::SkeletonForce::AsPrinted, gs::KernelGradient::Plain,
                                    gs::PressureGradient::Consistent>;

}  // namespace

// u = 3x - 2z + 0.5, w = -x + 4z on a lattice jittered by 0.3 l0: with L every particle's gradient is exact,
// at the block's edges too (a corner may fall back to the identity); without it the interior alone is off
// by several per cent.
TEST(KernelCorrection, CorrectedGradientOfALinearFieldIsExactOnADisorderedSet) {
  gs::ParticleSet ps = block(0.3, 7);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.u[i] = 3.0 * ps.x[i] - 2.0 * ps.z[i] + 0.5;
    ps.w[i] = -ps.x[i] + 4.0 * ps.z[i];
  }
  const Built s(ps);
  const auto corrected = velocity_gradient<true>(s), plain = velocity_gradient<false>(s);
  double worst = 0.0, worst_plain = 0.0;
  std::size_t identity = 0;
  for (std::uint32_t i = 0; i < s.ps.size(); ++i) {
    if (is_identity(s.correction.view().at(i))) {
      ++identity;
      continue;
    }
    const auto& c = corrected[i];
    worst = std::max(
        {worst, std::abs(c.dudx - 3.0), std::abs(c.dudz + 2.0), std::abs(c.dwdx + 1.0), std::abs(c.dwdz - 4.0)});
    if (interior(s.ps, i)) {
      const auto& p = plain[i];
      worst_plain = std::max({worst_plain, std::abs(p.dudx - 3.0), std::abs(p.dudz + 2.0), std::abs(p.dwdx + 1.0),
                              std::abs(p.dwdz - 4.0)});
    }
  }
  std::printf(
      "linear field, jitter 0.3 l0: largest error of a component (of size 1 to 4) %.2e corrected (all "
      "but %zu fallback particles), %.3f uncorrected (interior)\n",
      worst, identity, worst_plain);
  EXPECT_EQ(identity, s.correction.fallbacks());
  EXPECT_LE(identity, 4U);  // at most the corners
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(worst_plain, 0.1);
}

// On a regular lattice M = -sum_b V_b F r (x) r is c I by symmetry, with c the lattice's second moment of the
// cubic spline at h = 1.2 l0 (the integral gives 1; the lattice sum is 0.92 % short), so L = I / c there.
TEST(KernelCorrection, MatrixIsAMultipleOfTheIdentityInsideARegularLattice) {
  const Built s(block(0.0, 0));
  const gs::CorrectionView L = s.correction.view();
  int n = 0;
  double off = 0.0, lo = 1e9, hi = 0.0;
  for (std::uint32_t i = 0; i < s.ps.size(); ++i) {
    if (!interior(s.ps, i)) continue;
    const gs::CorrectionMatrix m = L.at(i);
    off = std::max({off, std::abs(m.xz), std::abs(m.xx - m.zz)});
    lo = std::min(lo, 1.0 / m.xx);
    hi = std::max(hi, 1.0 / m.xx);
    ++n;
  }
  std::printf("regular lattice: M = c I with c in [%.6f, %.6f], off-identity part %.1e\n", lo, hi, off);
  EXPECT_GT(n, 0);
  EXPECT_LT(off, 1e-12);
  EXPECT_NEAR(lo, 0.99079, 1e-5);
  EXPECT_NEAR(hi, 0.99079, 1e-5);
}

// The corrected terms with L = I are the uncorrected ones (to rounding), so the option changes nothing but
// the matrix.
TEST(KernelCorrection, CorrectedTermsWithTheIdentityAreTheUncorrectedOnes) {
  const gs::Side A{0.3, -0.2, 1003.0, 1500.0, 0.09, 0.4}, B{-0.1, 0.5, 998.0, 900.0, 0.11, 0.8};
  const gs::Pair pr{0,  1, 0.004, -0.007, 0.004 * 0.004 + 0.007 * 0.007, gs::CubicSpline(h).F(std::hypot(0.004, 0.007)),
                    0.0};
  const gs::PairFactors f = gs::pair_factors(A, B, pr, 0.01 * h * h);
  const gs::CorrectionMatrix I{1.0, 0.0, 1.0};
  const gs::CorrectedGradients gi = gs::corrected_gradients(pr, I, I);
  auto expect_same = [](const gs::VectorShare& a, const gs::VectorShare& b) {
    const double scale = std::abs(a.xa) + std::abs(a.za) + std::abs(a.xb) + std::abs(a.zb);
    EXPECT_NEAR(a.xa, b.xa, 1e-14 * scale);
    EXPECT_NEAR(a.za, b.za, 1e-14 * scale);
    EXPECT_NEAR(a.xb, b.xb, 1e-14 * scale);
    EXPECT_NEAR(a.zb, b.zb, 1e-14 * scale);
  };
  expect_same(gs::laminar_viscous_term(A, B, pr, f, 1.0), gs::laminar_viscous_term(A, B, pr, f, 1.0, gi));
  const gs::Stress ta{10.0, -3.0, 4.0}, tb{-2.0, 5.0, 1.0};
  expect_same(gs::stress_term(A, B, ta, tb, pr, f), gs::stress_term(A, B, ta, tb, f, gi));
  // w = 0: Eq. (2)'s symmetric pressure term.
  expect_same(gs::pressure_term(A, B, pr, f), gs::corrected_pressure_term(A, B, pr, f, gi, 0.0, 0.0));
}

// The viscous term of u = (z - z_a)^2 at a (so that grad u_a = 0 and only the second-order part of the
// operator is measured) should be 2 nu. On a lattice jittered by 0.1 l0, L brings the term closer to it.
// The first-order part (the error for a linear field, 2 sum_b V_b F r_ab . grad u_a) is not corrected:
// for the shear flow u = z (Laplacian 0) both give the same error.
TEST(KernelCorrection, CorrectedViscousTermIsCloserToTheLaplacianOfAQuadraticField) {
  const double nu = 1e-3, mu = rho0 * nu;
  for (const double jitter : {0.1, 0.3}) {
    const Built s(block(jitter, 3));
    const gs::CubicSpline k(h);
    const gs::CorrectionView L = s.correction.view();
    double e_plain = 0.0, e_corr = 0.0, s_plain = 0.0, s_corr = 0.0;
    int n = 0;
    for (std::uint32_t a = 0; a < s.ps.size(); ++a) {
      if (!interior(s.ps, a)) continue;
      double q_plain = 0.0, q_corr = 0.0, l_plain = 0.0, l_corr = 0.0;
      for (std::uint32_t b = 0; b < s.ps.size(); ++b) {
        const double dx = s.ps.x[a] - s.ps.x[b], dz = s.ps.z[a] - s.ps.z[b], r2 = dx * dx + dz * dz;
        if (b == a || r2 >= 4 * h * h) continue;
        const gs::Pair pr{a, b, dx, dz, r2, k.F(std::sqrt(r2)), 0.0};
        gs::Side A = gs::load_side(s.ps, a), B = gs::load_side(s.ps, b);
        const gs::PairFactors f = gs::pair_factors(A, B, pr, 0.01 * h * h);
        const gs::CorrectedGradients cg = gs::corrected_gradients(pr, L.at(a), L.at(b));
        A.u = 0.0;
        B.u = dz * dz;  // (z_b - z_a)^2
        q_plain += gs::laminar_viscous_term(A, B, pr, f, mu).xa;
        q_corr += gs::laminar_viscous_term(A, B, pr, f, mu, cg).xa;
        A.u = s.ps.z[a];
        B.u = s.ps.z[b];
        l_plain += gs::laminar_viscous_term(A, B, pr, f, mu).xa;
        l_corr += gs::laminar_viscous_term(A, B, pr, f, mu, cg).xa;
      }
      e_plain += (q_plain - 2.0 * nu) * (q_plain - 2.0 * nu);
      e_corr += (q_corr - 2.0 * nu) * (q_corr - 2.0 * nu);
      s_plain += l_plain * l_plain;
      s_corr += l_corr * l_corr;
      ++n;
    }
    const double rms_plain = std::sqrt(e_plain / n) / (2.0 * nu), rms_corr = std::sqrt(e_corr / n) / (2.0 * nu);
    const double shear_plain = std::sqrt(s_plain / n) / (2.0 * nu), shear_corr = std::sqrt(s_corr / n) / (2.0 * nu);
    std::printf(
        "viscous term, jitter %.1f l0, RMS error over 2 nu: (z - z_a)^2 %.4f uncorrected, %.4f corrected "
        "(ratio %.3f); shear u = z (1 m/s per m) %.3f uncorrected, %.3f corrected\n",
        jitter, rms_plain, rms_corr, rms_corr / rms_plain, shear_plain, shear_corr);
    EXPECT_LT(rms_corr, 0.5 * rms_plain) << "jitter " << jitter;
    EXPECT_NEAR(shear_corr, shear_plain, 0.1 * shear_plain) << "jitter " << jitter;
  }
}

// p = rho0 g (H - z) on a lattice jittered by 0.3 l0: the consistent pressure gradient gives the vertical
// rate g at every particle (edges and free surface too, all but a corner that may fall back), the symmetric
// Eq. (2) does not; a uniform pressure gives no force at all. Here the weight w is 1 wherever L is corrected.
TEST(KernelCorrection, ConsistentPressureGradientOfAHydrostaticFieldIsRhoGOnADisorderedSet) {
  gs::ParticleSet ps = block(0.3, 5);
  const double H = nz * l0;
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = rho0 * g * (H - ps.z[i]);
  const double off = std::numeric_limits<double>::infinity();  // w = 1 wherever L is corrected
  const Built s(ps, gs::KernelCorrection(gs::KernelCorrection::default_min_determinant, off));
  EXPECT_EQ(s.correction.symmetric_pressure(), s.correction.fallbacks());  // no truncation mark
  const auto consistent = vertical_rates<Consistent>(s), symmetric = vertical_rates<Symmetric>(s);
  double worst = 0.0, worst_symmetric = 0.0;
  for (std::uint32_t i = 0; i < s.ps.size(); ++i) {
    if (s.correction.view().consistent[i] == 1.0) worst = std::max(worst, std::abs(consistent[i] - g) / g);
    if (interior(s.ps, i)) worst_symmetric = std::max(worst_symmetric, std::abs(symmetric[i] - g) / g);
  }
  std::printf(
      "hydrostatic field, jitter 0.3 l0: largest |a_z - g| / g %.2e consistent (all but %zu fallback "
      "particles), %.3f symmetric (interior)\n",
      worst, s.correction.fallbacks(), worst_symmetric);
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(worst_symmetric, 0.1);

  gs::ParticleSet uniform = s.ps;
  std::fill(uniform.p.begin(), uniform.p.end(), 2000.0);
  const Built u(uniform, gs::KernelCorrection(gs::KernelCorrection::default_min_determinant, off));
  const auto still = vertical_rates<Consistent>(u);
  for (std::uint32_t i = 0; i < u.ps.size(); ++i) {
    if (u.correction.view().consistent[i] == 1.0) {
      EXPECT_NEAR(still[i], 0.0, 1e-9);
    }
  }
  // With the default weights, this disordered set keeps Eq. (2) alone at most particles.
  const Built marked(ps);
  std::printf("jitter 0.3 l0: %zu of %zu particles keep the symmetric pressure term at the default truncation %.2g\n",
              marked.correction.symmetric_pressure(), ps.size(), gs::KernelCorrection::default_max_truncation);
}

// With the default weights, the two rows at the edges of a regular block keep Eq. (2)'s symmetric term (w = 0;
// a particle's shares all follow its own weight, so its rate is Eq. 2's) and the interior the consistent one
// (w = 1: S vanishes there).
TEST(KernelCorrection, TruncatedParticlesKeepTheSymmetricPressureTerm) {
  gs::ParticleSet ps = block(0.0, 0);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = rho0 * g * (nz * l0 - ps.z[i]);
  const Built s(ps);
  const auto consistent = vertical_rates<Consistent>(s), symmetric = vertical_rates<Symmetric>(s);
  const gs::CorrectionView L = s.correction.view();
  std::size_t marked = 0;
  for (std::uint32_t i = 0; i < s.ps.size(); ++i) {
    if (L.consistent[i] == 0.0) {
      ++marked;
      EXPECT_FALSE(interior(s.ps, i)) << "at (" << s.ps.x[i] << ", " << s.ps.z[i] << ")";
      EXPECT_NEAR(consistent[i], symmetric[i], 1e-12 * std::abs(symmetric[i]));
    } else {
      EXPECT_NEAR(consistent[i], g, 1e-10 * g);
    }
  }
  EXPECT_EQ(marked, s.correction.symmetric_pressure());
  EXPECT_GT(marked, 0U);
  std::printf("regular block: %zu of %zu particles keep the symmetric pressure term\n", marked, s.ps.size());
}

// The stress term keeps Eq. (2)'s sum (phi_a tau_a + phi_b tau_b): with L it is L (div tau) + 2 tau_a L S_a, so
// L corrects the divergence of tau_xz = c z on a regular lattice but not the error 2 tau_a S_a of a disordered
// one, which grows with tau_a (here tau_xz = c z at z up to 0.2 m).
TEST(KernelCorrection, CorrectedStressTermKeepsTheZerothOrderErrorOfTheSumForm) {
  const double c = 3.0;
  for (const double jitter : {0.0, 0.3}) {
    const Built s(block(jitter, 9));
    const gs::CubicSpline k(h);
    const gs::CorrectionView L = s.correction.view();
    double e_plain = 0.0, e_corr = 0.0;
    int n = 0;
    for (std::uint32_t a = 0; a < s.ps.size(); ++a) {
      if (!interior(s.ps, a)) continue;
      double f_plain = 0.0, f_corr = 0.0;
      for (std::uint32_t b = 0; b < s.ps.size(); ++b) {
        const double dx = s.ps.x[a] - s.ps.x[b], dz = s.ps.z[a] - s.ps.z[b], r2 = dx * dx + dz * dz;
        if (b == a || r2 >= 4 * h * h) continue;
        const gs::Pair pr{a, b, dx, dz, r2, k.F(std::sqrt(r2)), 0.0};
        const gs::Side A = gs::load_side(s.ps, a), B = gs::load_side(s.ps, b);
        const gs::PairFactors f = gs::pair_factors(A, B, pr, 0.0);
        const gs::Stress ta{0.0, c * s.ps.z[a], 0.0}, tb{0.0, c * s.ps.z[b], 0.0};
        f_plain += gs::stress_term(A, B, ta, tb, pr, f).xa;
        f_corr += gs::stress_term(A, B, ta, tb, f, gs::corrected_gradients(pr, L.at(a), L.at(b))).xa;
      }
      const double exact = -c / rho0;
      e_plain += (f_plain - exact) * (f_plain - exact);
      e_corr += (f_corr - exact) * (f_corr - exact);
      ++n;
    }
    const double rms_plain = std::sqrt(e_plain / n) * rho0 / c, rms_corr = std::sqrt(e_corr / n) * rho0 / c;
    std::printf("stress term, tau_xz = c z, jitter %.1f l0: RMS error over c / rho %.4f uncorrected, %.4f corrected\n",
                jitter, rms_plain, rms_corr);
    if (jitter == 0.0) {
      EXPECT_LT(rms_corr, 1e-10);
      EXPECT_GT(rms_plain, 1e-3);
    } else {
      EXPECT_GT(rms_corr, 0.5 * rms_plain);
    }
  }
}

// The corrected groups, stress and velocity gradient included, give the same numbers for any thread count,
// on a disordered set with walls and porosity (the pair loop's blocks do not depend on it).
TEST(KernelCorrection, CorrectedRatesAreTheSameForAnyThreadCount) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0), phi(0.3, 1.0);
  gs::ParticleSet ps = block(0.25, 11);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.z[i] < 2 * l0) ps.kind[i] = gs::Kind::Wall;
    ps.u[i] = u(rng);
    ps.w[i] = u(rng);
    ps.p[i] = 1000.0 * (1.0 + u(rng));
    ps.rho[i] = rho0 * (1.0 + 0.01 * u(rng));
    ps.phi[i] = phi(rng);
  }
  auto run = [&](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    const Built s(ps);
    const std::size_t n = s.ps.size();
    std::vector<double> drho(n), ax(n), az(n);
    std::vector<gs::Stress> tau(n);
    for (std::size_t i = 0; i < n; ++i) tau[i] = {1e3 * s.ps.x[i], 1e4 * s.ps.z[i] * s.ps.z[i], -1e3 * s.ps.z[i]};
    std::vector<gs::VelocityGradient> grad(n, gs::VelocityGradient{0, 0, 0, 0});
    gs::wcsph::Rates<gs::Turbulence::SubParticleStress, gs::SkeletonForce::AsPrinted, gs::KernelGradient::Corrected,
                     gs::PressureGradient::Consistent>
        group{s.ps, drho.data(), ax.data(), az.data(), 0.05, 0.01 * h * h, tau.data(), grad.data()};
    group.correction = s.correction.view();
    gs::for_each_pair(s.nl, s.ps, gs::Domain{}, gs::CubicSpline(h), group);
    omp_set_num_threads(saved);
    std::vector<double> all = ax;
    all.insert(all.end(), az.begin(), az.end());
    for (const auto& g : grad) all.insert(all.end(), {g.dudx, g.dudz, g.dwdx, g.dwdz});
    return all;
  };
  EXPECT_EQ(run(1), run(2));
}
