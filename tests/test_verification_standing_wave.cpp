// The standing wave in a closed tank (cases/standing_wave.toml, l0 = 20 mm, three periods): the period
// of the first mode against linear theory for both schemes, and their energy decay against the viscous
// rates, printed.
#include <gtest/gtest.h>

#include <cstdio>

#include "observers/diagnostics.hpp"
#include "observers/standing_wave.hpp"
#include "case_runner.hpp"

namespace {

constexpr double L = 1.0, H = 0.5, A = 0.025, g = 9.81, nu = 1e-6, rho0 = 1000.0;

gs::StandingWaveFit run(const std::string& scheme) {
  const gs::Observer gauges = gs::standing_wave_observer(L);
  std::vector<double> t, d, kinetic;
  gs::testing::run_case("standing_wave.toml", {"numerics.scheme=\"" + scheme + "\""}, [&](const gs::SimState& s) {
    const auto levels = gauges.measure(s);
    t.push_back(s.time);
    d.push_back(levels[0] - levels[1]);
    kinetic.push_back(gs::measure(s).kinetic);
  });
  const auto f = gs::fit_standing_wave(t, d, kinetic);
  const auto theory = gs::standing_wave_theory(L, H, A, g, nu, rho0);
  std::printf(
      "standing wave, %s: period %.4f s against %.4f s (%+.2f %%); energy decay %.4g 1/s from the surface, %.4g 1/s "
      "from the kinetic energy, against the viscous %.3g 1/s (bulk) and %.3g 1/s (no-slip walls)\n",
      scheme.c_str(), f.period, theory.period, 100.0 * (f.period / theory.period - 1.0), 2.0 * f.amplitude_rate,
      f.kinetic_energy_rate, theory.bulk_energy_rate, theory.no_slip_energy_rate);
  return f;
}

double period_error(const gs::StandingWaveFit& f) {
  return f.period / gs::standing_wave_theory(L, H, A, g, nu, rho0).period - 1.0;
}

}  // namespace

// ISPH's period is about that of the tank the fluid fills, half a spacing clear of each wall's
// particles, with the rest from the coarse surface (docs/verification.md, "Standing wave").
TEST(VerificationStandingWaveIsph, PeriodFollowsLinearTheory) {
  const auto f = run("isph");
  ASSERT_GE(f.crossings, 5);
  EXPECT_NEAR(period_error(f), 0.0, 0.03);
  EXPECT_GT(f.amplitude_rate, 0.0);
}

// WCSPH's wave is fast at this coarse spacing and converges slowly from below (docs/verification.md);
// 8 % leaves room for the coarse run and fails a scheme that loses the mode.
TEST(VerificationStandingWaveWcsph, PeriodFollowsLinearTheory) {
  const auto f = run("wcsph");
  ASSERT_GE(f.crossings, 5);
  EXPECT_NEAR(period_error(f), 0.0, 0.08);
  EXPECT_GT(f.amplitude_rate, 0.0);
}
