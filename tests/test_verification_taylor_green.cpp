// Taylor-Green vortex at Re = 100 on the periodic unit square (cases/taylor_green.toml: the
// incompressible scheme, l0 = 0.02, 2,500 particles, no walls): the amplitude of the velocity mode
// decays as exp(-8 pi^2 t / Re) and the pressure is -(rho U0^2 / 4)(cos 4 pi x + cos 4 pi z) exp(-16 pi^2 t / Re)
// (Taylor & Green 1937).
//
// The amplitude is the least-squares projection of the particle velocities on the mode, robust
// against single particles; the pressure error is the RMS of (p - mean) - (p_exact - mean) over its
// amplitude. The case shifts the particles (Fickian shifting, fixes/particle_shifting.hpp): without it
// the decay is faster than the analytic one by an error that grows with the number of steps
// (docs/verification.md, "Taylor-Green vortex").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "case_runner.hpp"

namespace {

constexpr double Re = 100.0, rho0 = 1000.0;
const double b = -8.0 * std::numbers::pi * std::numbers::pi / Re;

struct Sample {
  double t, amplitude, pressure_error;
};

Sample measure(const gs::SimState& s) {
  const auto& ps = s.particles;
  const double k = 2.0 * std::numbers::pi;
  double uu = 0.0, mm = 0.0, pmean = 0.0, emean = 0.0;
  const std::size_t n = ps.size();
  std::vector<double> exact(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double um = -std::cos(k * ps.x[i]) * std::sin(k * ps.z[i]),
                 wm = std::sin(k * ps.x[i]) * std::cos(k * ps.z[i]);
    uu += ps.u[i] * um + ps.w[i] * wm;
    mm += um * um + wm * wm;
    exact[i] = -0.25 * rho0 * (std::cos(2 * k * ps.x[i]) + std::cos(2 * k * ps.z[i])) * std::exp(2 * b * s.time);
    pmean += ps.p[i] / n;
    emean += exact[i] / n;
  }
  double e2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) e2 += std::pow((ps.p[i] - pmean) - (exact[i] - emean), 2) / n;
  return {s.time, uu / mm, std::sqrt(e2) / (0.25 * rho0 * std::exp(2 * b * s.time))};
}

const std::vector<Sample>& history() {
  static const std::vector<Sample> h = [] {
    std::vector<Sample> r;
    gs::testing::run_case("taylor_green.toml", {"output.diagnostics_interval=0.05"},
                          [&](const gs::SimState& s) { r.push_back(measure(s)); });
    for (const Sample& x : r)
      if (std::fmod(x.t + 1e-9, 0.2) < 0.02)
        std::printf("taylor-green: t = %.2f  amplitude %.4f, exact %.4f (%+.1f %%), pressure error %.1f %%\n", x.t,
                    x.amplitude, std::exp(b * x.t), 100.0 * (x.amplitude / std::exp(b * x.t) - 1.0),
                    100.0 * x.pressure_error);
    return r;
  }();
  return h;
}

}  // namespace

// Within 5 % of exp(-8 pi^2 t / Re) up to t = 1.
TEST(VerificationTaylorGreen, VelocityDecaysAtTheViscousRate) {
  const auto& h = history();
  ASSERT_GT(h.back().t, 0.99);
  for (const Sample& s : h) {
    const double err = s.amplitude / std::exp(b * s.t) - 1.0;
    EXPECT_LT(std::abs(err), 0.05) << "t = " << s.t;
  }
}

// The error is largest while shifting breaks up the initial lattice, which the vortex's strain
// stretches (before t = 0.38), and far smaller after.
TEST(VerificationTaylorGreen, PressureHasTheAnalyticShape) {
  for (const Sample& s : history()) {
    if (s.t > 0.0) {
      EXPECT_LT(s.pressure_error, s.t < 0.38 ? 0.35 : 0.10) << "t = " << s.t;
    }
  }
}
