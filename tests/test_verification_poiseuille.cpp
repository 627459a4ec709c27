// Plane Poiseuille flow started from rest (cases/poiseuille.toml, Morris, Fox & Zhu 1997):
// the SPH velocity profile against the series solution during start-up and at steady state.
//
// On a lattice, the SPH viscous operator has a consistency error that depends on h/l0 and not on
// l0 (docs/verification.md, "Plane Poiseuille flow"), smallest near h = 1.3 l0. The 2 % check therefore
// runs at h = 1.3 l0; the paper's h = 1.2 l0 is checked against the 3 % that its lattice error allows.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "case_runner.hpp"

namespace {

constexpr double L = 1.0e-3, nu = 1.0e-6, F = 2.0e-4;
constexpr double u_max = F * L * L / (8.0 * nu);

// u(z, t) = F/(2 nu) z (L - z) - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi z/L) exp(-(2n+1)^2 pi^2 nu t/L^2)
double morris(double z, double t) {
  double u = F / (2.0 * nu) * z * (L - z);
  for (int n = 0; n < 200; ++n) {
    const double k = 2.0 * n + 1.0, pi = std::numbers::pi;
    u -= 4.0 * F * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(k * pi * z / L) *
         std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

struct Sample {
  double time, max_error;  // max over fluid particles of |u - u_exact| / u_max
};

std::vector<Sample> run(const std::string& smoothing_ratio) {
  std::vector<Sample> out;
  const std::vector<double> times{0.0225, 0.045, 0.1125, 0.225, 1.0};
  gs::testing::run_case("poiseuille.toml",
                        {"numerics.particle_spacing=5e-5", "numerics.smoothing_ratio=" + smoothing_ratio,
                         "numerics.end_time=1.0", "output.diagnostics_interval=0"},
                        [&](const gs::SimState& st) {
                          for (double t : times) {
                            if (st.time < t || (!out.empty() && out.back().time >= t)) continue;
                            double worst = 0.0;
                            for (std::size_t i = 0; i < st.particles.size(); ++i)
                              if (st.particles.kind[i] == gs::Kind::Fluid)
                                worst = std::max(
                                    worst, std::abs(st.particles.u[i] - morris(st.particles.z[i], st.time)) / u_max);
                            out.push_back({st.time, worst});
                          }
                        });
  for (const auto& x : out)
    std::printf("poiseuille, h/l0 = %s: t = %.4f s, max |u - u_Morris| / u_max = %.4f\n", smoothing_ratio.c_str(),
                x.time, x.max_error);
  return out;
}

const std::vector<Sample>& samples() {
  static const std::vector<Sample> s = run("1.3");
  return s;
}

}  // namespace

TEST(VerificationPoiseuille, StartUpProfilesWithinFivePercent) {
  const auto& s = samples();
  ASSERT_EQ(s.size(), 5u);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) EXPECT_LT(s[k].max_error, 0.05) << "t = " << s[k].time;
}

TEST(VerificationPoiseuille, SteadyProfileWithinTwoPercent) {
  const auto& s = samples();
  ASSERT_EQ(s.size(), 5u);
  EXPECT_LT(s.back().max_error, 0.02);
}

TEST(VerificationPoiseuille, SteadyProfileAtPaperSmoothingWithinThreePercent) {
  const auto s = run("1.2");
  ASSERT_EQ(s.size(), 5u);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) EXPECT_LT(s[k].max_error, 0.05) << "t = " << s[k].time;
  EXPECT_LT(s.back().max_error, 0.03);
}
