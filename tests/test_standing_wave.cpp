// The standing wave's linear theory and the fit of period and decay to gauge series.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "observers/standing_wave.hpp"

namespace {

constexpr double pi = std::numbers::pi;

// L = 1 m, H = 0.5 m: k H = pi / 2, omega^2 = g pi tanh(pi / 2).
TEST(StandingWave, TheoryGivesTheDispersionRelationAndTheViscousRates) {
  const auto t = gs::standing_wave_theory(1.0, 0.5, 0.025, 9.81, 1e-6, 1000.0);
  EXPECT_NEAR(t.k, pi, 1e-12);
  EXPECT_NEAR(t.omega, std::sqrt(9.81 * pi * std::tanh(pi / 2.0)), 1e-12);
  EXPECT_NEAR(t.period, 1.18180, 1e-4);
  EXPECT_NEAR(t.bulk_energy_rate, 4e-6 * pi * pi, 1e-15);
  EXPECT_GT(t.no_slip_energy_rate, t.bulk_energy_rate);
  EXPECT_NEAR(t.wave_energy, 0.25 * 1000.0 * 9.81 * 0.025 * 0.025, 1e-12);
  // The Stokes layers' share grows as sqrt(nu), the bulk's as nu.
  const auto t4 = gs::standing_wave_theory(1.0, 0.5, 0.025, 9.81, 4e-6, 1000.0);
  EXPECT_NEAR(t4.no_slip_energy_rate - t4.bulk_energy_rate, 2.0 * (t.no_slip_energy_rate - t.bulk_energy_rate), 1e-12);
}

// A damped cosine sampled every 10 ms, with a little jitter about zero: the period and both rates back.
TEST(StandingWave, FitRecoversPeriodAndDecay) {
  const double period = 1.2, gamma = 0.3, omega = 2.0 * pi / period;
  std::vector<double> t, d, kinetic;
  for (int i = 0; i <= 500; ++i) {
    const double s = 0.01 * i;
    t.push_back(s);
    d.push_back(0.05 * std::exp(-0.5 * gamma * s) * std::cos(omega * s) + 1e-5 * std::sin(977.0 * s));
    kinetic.push_back(std::exp(-gamma * s) * std::pow(std::sin(omega * s), 2));
  }
  const auto f = gs::fit_standing_wave(t, d, kinetic);
  EXPECT_EQ(f.crossings, 8);
  EXPECT_NEAR(f.period, period, 1e-3);
  EXPECT_NEAR(2.0 * f.amplitude_rate, gamma, 0.01);
  EXPECT_NEAR(f.kinetic_energy_rate, gamma, 0.01);
  EXPECT_NEAR(f.first_extreme, 0.05, 1e-4);
}

TEST(StandingWave, FitOfTooShortASeriesIsNaN) {
  const auto f = gs::fit_standing_wave({0.0, 0.1, 0.2}, {0.05, 0.049, 0.048}, {0.0, 0.1, 0.2});
  EXPECT_EQ(f.crossings, 0);
  EXPECT_TRUE(std::isnan(f.period));
  EXPECT_TRUE(std::isnan(f.amplitude_rate));
}

}  // namespace
