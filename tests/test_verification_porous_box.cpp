// Flow through a porous box (cases/porous_box.toml): periodic in x, driven along x, the steady
// velocity away from the walls against Ergun's balance f = (K_v + K_d u) u (Eq. 4), which the
// semi-implicit drag must reach although its relaxation time 1/K ~ 0.2 s spans only ~15 steps here.
// The paper's weakly compressible scheme, and the incompressible one with its particle pressure
// equation, whose operator div(phi / (1 + dt K) grad p) carries the drag. Its time step is
// capped at 0.01 s (dt K ~ 0.05), as the first-order drag would otherwise lag the start-up at the force
// limit's dt ~ 0.1 s.
#include <gtest/gtest.h>

#include <cmath>

#include "built_schemes.hpp"
#include "case_runner.hpp"

namespace {

struct Result {
  double u_mid = 0.0, u_ergun = 0.0, w_max = 0.0;
  double worst_transient = 0.0;  // largest |u_mid / u_ode - 1| during the start-up (t <= 0.5 s)
};

// The start-up from rest of the uniform flow, du/dt = f - (kv + kd u) u, by RK4 with a fine step.
double start_up(double kv, double kd, double f, double t) {
  auto rhs = [&](double u) { return f - (kv + kd * u) * u; };
  const int n = 20000;
  const double h = t / n;
  double u = 0.0;
  for (int i = 0; i < n; ++i) {
    const double k1 = rhs(u), k2 = rhs(u + 0.5 * h * k1), k3 = rhs(u + 0.5 * h * k2), k4 = rhs(u + h * k3);
    u += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return u;
}

Result run(const std::vector<std::string>& overrides, const char* name) {
  Result out;
  const double phi = 0.25, d = 0.02, nu = 1e-6, f = 0.026487;
  const double kv = 150.0 * (1 - phi) * (1 - phi) / (phi * phi) * nu / (d * d), kd = 1.75 * (1 - phi) / (phi * d);
  out.u_ergun = (-kv + std::sqrt(kv * kv + 4 * kd * f)) / (2 * kd);
  gs::testing::run_case("porous_box.toml", overrides, [&](const gs::SimState& s) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      if (s.particles.kind[i] != gs::Kind::Fluid) continue;
      out.w_max = std::max(out.w_max, std::abs(s.particles.w[i]));
      if (s.particles.z[i] < 0.05 || s.particles.z[i] > 0.15) continue;
      sum += s.particles.u[i];
      ++count;
    }
    out.u_mid = sum / count;
    if (s.time > 0.0 && s.time <= 0.5)
      out.worst_transient = std::max(out.worst_transient, std::abs(out.u_mid / start_up(kv, kd, f, s.time) - 1.0));
  });
  std::printf(
      "porous box, %s: u = %.6g m/s in the middle half, Ergun %.6g m/s (%+.3f %%), |w| max %.3g m/s, "
      "start-up within %.2f %% of the ODE\n",
      name, out.u_mid, out.u_ergun, 100 * (out.u_mid / out.u_ergun - 1), out.w_max, 100 * out.worst_transient);
  return out;
}

const Result& result() {
  static const Result r = run({}, "wcsph");
  return r;
}

const Result& particle_ppe() {
  static const Result r =
      run({"numerics.scheme=\"isph\"", "isph.pressure_equation=\"particle\"", "numerics.max_time_step=0.01"},
          "isph, particle pressure equation, dt <= 0.01 s");
  return r;
}

}  // namespace

TEST(VerificationPorousBox, SteadyVelocityMatchesErgunWithinOnePercent) {
  EXPECT_NEAR(result().u_mid / result().u_ergun, 1.0, 0.01);
}

TEST(VerificationPorousBox, FlowStaysParallel) { EXPECT_LT(result().w_max, 0.01 * result().u_ergun); }

// The start-up from rest follows du/dt = f - (K_v + K_d u) u: the semi-implicit drag is accurate in
// time, not only at steady state (dt K ~ 0.08 here).
TEST(VerificationPorousBox, StartUpFollowsTheDragOde) { EXPECT_LT(result().worst_transient, 0.02); }

TEST(VerificationPorousBox, ParticlePressureEquationReachesErgunWithinOnePercent) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  EXPECT_NEAR(particle_ppe().u_mid / particle_ppe().u_ergun, 1.0, 0.01);
  EXPECT_LT(particle_ppe().w_max, 0.01 * particle_ppe().u_ergun);
}

TEST(VerificationPorousBox, ParticlePressureEquationStartUpFollowsTheDragOde) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  EXPECT_LT(particle_ppe().worst_transient, 0.02);
}
