// The gradient options beyond the paper on whole runs of cases/still_water.toml at l0 = 10 mm: off by default, they leave a
// run bit-for-bit as it was; on, still water stays near hydrostatic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "built_schemes.hpp"
#include "observers/water_level.hpp"
#include "case_runner.hpp"

namespace {

constexpr double rho0 = 1000.0, g = 9.81, tank_length = 0.4;

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& extra) {
  base.insert(base.end(), extra.begin(), extra.end());
  return base;
}

const std::vector<std::string> short_run{"numerics.particle_spacing=0.01", "numerics.end_time=0.05"};

// The final particle arrays of a run.
gs::ParticleSet final_particles(const std::vector<std::string>& overrides) {
  auto r = gs::testing::run_case("still_water.toml", overrides, [](const gs::SimState&) {});
  return r.setup.state->particles;
}

bool identical(const gs::ParticleSet& a, const gs::ParticleSet& b) {
  return a.x == b.x && a.z == b.z && a.u == b.u && a.w == b.w && a.rho == b.rho && a.p == b.p;
}

struct Calm {
  double pressure_rms = 0.0;  // time mean of the RMS of (p - rho0 g (level - z)) / (rho0 g level), t >= 0.25 s
  double max_speed = 0.0;     // largest fluid speed, t >= 0.25 s
};

// Still water for 1 s: how far the pressure strays from hydrostatic, with the level of the water at the
// tank's centre (water_level) as the surface.
Calm still_water(const std::vector<std::string>& options) {
  Calm c;
  int samples = 0;
  gs::testing::run_case(
      "still_water.toml",
      with({"numerics.particle_spacing=0.01", "numerics.end_time=1.0", "output.diagnostics_interval=0.05"}, options),
      [&](const gs::SimState& s) {
        if (s.time < 0.25) return;
        const auto& ps = s.particles;
        const double level = gs::water_level(s, 0.5 * tank_length, 0.0);
        double sum = 0.0;
        int n = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
          if (ps.kind[i] != gs::Kind::Fluid) continue;
          const double d = (ps.p[i] - rho0 * g * (level - ps.z[i])) / (rho0 * g * level);
          sum += d * d;
          ++n;
          c.max_speed = std::max(c.max_speed, std::hypot(ps.u[i], ps.w[i]));
        }
        c.pressure_rms += std::sqrt(sum / n);
        ++samples;
      });
  c.pressure_rms /= samples;
  return c;
}

}  // namespace

TEST(GradientOptions, OffByDefaultAndWhenSetFalseTheRunIsUnchanged) {
  const gs::ParticleSet absent = final_particles(short_run);
  const gs::ParticleSet off = final_particles(
      with(short_run, {"numerics.kernel_gradient_correction=false", "wcsph.pressure_gradient=\"symmetric\""}));
  EXPECT_TRUE(identical(absent, off));
  // The options do reach the run.
  EXPECT_FALSE(identical(absent, final_particles(with(short_run, {"numerics.kernel_gradient_correction=true"}))));
  EXPECT_FALSE(identical(absent, final_particles(with(short_run, {"wcsph.pressure_gradient=\"corrected\""}))));
}

TEST(GradientOptions, IsphKernelCorrectionIsOffByDefaultAndReachesTheRun) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  const std::vector<std::string> isph = with(short_run, {"numerics.scheme=\"isph\"", "numerics.end_time=0.1"});
  const gs::ParticleSet absent = final_particles(isph);
  EXPECT_TRUE(identical(absent, final_particles(with(isph, {"numerics.kernel_gradient_correction=false"}))));
  EXPECT_FALSE(identical(absent, final_particles(with(isph, {"numerics.kernel_gradient_correction=true"}))));
}

// Still water for 1 s with both options on stays as near hydrostatic as with Eq. (2)'s symmetric pressure
// term. The bounds (1.2 and 1.05 times the symmetric deviation, twice its largest speed) leave room for thread
// order and compilers; the figures, and those of longer runs, are in docs/verification.md, "Still water".
TEST(GradientOptions, StillWaterWithTheCorrectedGradientsStaysNearHydrostaticForOneSecond) {
  const Calm symmetric = still_water({});
  const Calm corrected =
      still_water({"numerics.kernel_gradient_correction=true", "wcsph.pressure_gradient=\"corrected\""});
  const Calm viscous = still_water({"numerics.kernel_gradient_correction=true"});
  std::printf(
      "still water, 0.25-1 s: pressure RMS deviation %.3f %% symmetric, %.3f %% corrected gradients, %.3f %% "
      "corrected viscous term only; largest speed %.4f, %.4f, %.4f m/s\n",
      100.0 * symmetric.pressure_rms, 100.0 * corrected.pressure_rms, 100.0 * viscous.pressure_rms, symmetric.max_speed,
      corrected.max_speed, viscous.max_speed);
  EXPECT_LT(corrected.pressure_rms, 1.2 * symmetric.pressure_rms);
  EXPECT_LT(viscous.pressure_rms, 1.05 * symmetric.pressure_rms);
  EXPECT_LT(corrected.max_speed, 2.0 * symmetric.max_speed);
}
