// Still water in a tank with the incompressible scheme (cases/still_water.toml, scheme = "isph",
// l0 = 10 mm): over 10,000 steps the pressure stays hydrostatic particle by particle and the water
// level stays put. WCSPH's figure on the same tank is printed beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "observers/water_level.hpp"
#include "case_runner.hpp"

namespace {

constexpr double L = 0.4, g = 9.81, rho0 = 1000.0, l0 = 0.01;

struct PressureFigures {
  double rms = 0.0;    // RMS of p - rho g d over the fluid particles, over rho g H
  double worst = 0.0;  // largest |p / (rho g d) - 1| over particles deeper than l0
  double worst_depth = 0.0;
};

// d below the mean water level, the fluid's volume over the tank's width above its bottom; both
// are l0/2 inside the wall particles (the first row and column of fluid sit l0 from them).
double mean_level(const gs::SimState& s) {
  double volume = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] == gs::Kind::Fluid) volume += s.particles.m[i] / rho0;
  return 0.5 * l0 + volume / (L - l0);
}

PressureFigures pressure_figures(const gs::SimState& s) {
  const auto& ps = s.particles;
  const double level = mean_level(s);
  PressureFigures f;
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    const double d = level - ps.z[i], hydro = rho0 * g * d;
    sum2 += (ps.p[i] - hydro) * (ps.p[i] - hydro);
    ++n;
    if (d > l0 && std::abs(ps.p[i] / hydro - 1.0) > f.worst) {
      f.worst = std::abs(ps.p[i] / hydro - 1.0);
      f.worst_depth = d;
    }
  }
  f.rms = std::sqrt(sum2 / n) / (rho0 * g * level);
  return f;
}

struct TankRun {
  PressureFigures end;
  double worst_rms = 0.0;  // largest RMS figure after the first second
  double level0 = 0.0, level_min = 1e9, level_max = -1e9;
  std::uint64_t steps = 0;
};

TankRun run(const std::string& scheme, const std::string& end_time, const std::vector<std::string>& extra = {},
            const std::function<void(const gs::SimState&)>& also = {}) {
  TankRun r;
  std::vector<std::string> overrides{"numerics.scheme=\"" + scheme + "\"", "numerics.particle_spacing=0.01",
                                     "numerics.end_time=" + end_time, "output.diagnostics_interval=0.5"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const auto c = gs::testing::run_case("still_water.toml", overrides,
                                       [&](const gs::SimState& s) {
                                         if (also) also(s);
                                         const double level = gs::water_level(s, 0.5 * L, 0.0);
                                         if (s.step == 0) r.level0 = level;
                                         r.level_min = std::min(r.level_min, level);
                                         r.level_max = std::max(r.level_max, level);
                                         if (s.time >= 1.0)
                                           r.worst_rms = std::max(r.worst_rms, pressure_figures(s).rms);
                                         r.end = pressure_figures(s);
                                         r.steps = s.step;
                                       });
  return r;
}

const TankRun& isph() {
  static const TankRun r = run("isph", "88");
  return r;
}

}  // namespace

TEST(VerificationIsphStillWater, RunsTenThousandSteps) { EXPECT_GE(isph().steps, 10000u); }

TEST(VerificationIsphStillWater, PressureIsHydrostaticAtEveryParticle) {
  const TankRun& r = isph();
  const TankRun w = run("wcsph", "2");
  std::printf(
      "still water after %llu steps: RMS of p - rho g d over rho g H: isph %.3f %% (worst after 1 s %.3f %%), "
      "wcsph %.3f %% (after 2 s, worst after 1 s %.3f %%)\n",
      static_cast<unsigned long long>(r.steps), 100.0 * r.end.rms, 100.0 * r.worst_rms, 100.0 * w.end.rms,
      100.0 * w.worst_rms);
  std::printf(
      "largest |p / (rho g d) - 1| below one spacing: isph %.3f %% at d = %.3f m, wcsph %.3f %% at d = %.3f m\n",
      100.0 * r.end.worst, r.end.worst_depth, 100.0 * w.end.worst, w.end.worst_depth);
  EXPECT_LT(r.end.worst, 0.01);
  EXPECT_LT(r.worst_rms, 0.005);
  EXPECT_LT(r.worst_rms, w.worst_rms);
}

TEST(VerificationIsphStillWater, WaterLevelStaysConstant) {
  const TankRun& r = isph();
  std::printf("still water level: %.5f m at the start, %.5f to %.5f m over the run\n", r.level0, r.level_min,
              r.level_max);
  EXPECT_LT((r.level_max - r.level0) / r.level0, 0.005);
  EXPECT_LT((r.level0 - r.level_min) / r.level0, 0.005);
}

// The same tank with the particle pressure equation (isph.pressure_equation = "particle", its default
// operators) for 10 s (1,150 steps). Its free surface is the top row of particles (p = 0 there), l0/2
// below the mean level that d is measured from above, so the pressure is rho g (d - l0/2): the figures
// against rho g d carry that offset, and those against rho g (z_s - z), z_s the surface particles'
// level, show the solve itself (the mesh PPE's figures: docs/verification.md).
namespace {

struct SurfaceFigures {
  double rms = 0.0, worst = 0.0, kinetic = 0.0;
};

SurfaceFigures from_surface(const gs::SimState& s) {
  const auto& ps = s.particles;
  double top = -1e9;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == gs::Kind::Fluid) top = std::max(top, ps.z[i]);
  SurfaceFigures f;
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    const double d = top - ps.z[i], hydro = rho0 * g * d;
    sum2 += (ps.p[i] - hydro) * (ps.p[i] - hydro);
    ++n;
    if (d > 0.5 * l0) f.worst = std::max(f.worst, std::abs(ps.p[i] / hydro - 1.0));
    f.kinetic += 0.5 * ps.m[i] * (ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
  }
  f.rms = std::sqrt(sum2 / n) / (rho0 * g * top);
  return f;
}

struct ParticleTankRun {
  TankRun tank;
  SurfaceFigures surface;
  double worst_surface_rms = 0.0, max_kinetic = 0.0;
};

const ParticleTankRun& particle_ppe() {
  static const ParticleTankRun r = [] {
    ParticleTankRun p;
    p.tank = run("isph", "10", {"isph.pressure_equation=\"particle\""}, [&](const gs::SimState& s) {
      p.surface = from_surface(s);
      if (s.step > 0)  // the set-up's pressure is hydrostatic from the mean level
        p.worst_surface_rms = std::max(p.worst_surface_rms, p.surface.rms);
      p.max_kinetic = std::max(p.max_kinetic, p.surface.kinetic);
    });
    return p;
  }();
  return r;
}

}  // namespace

TEST(VerificationIsphParticlePpeStillWater, PressureIsHydrostaticAtEveryParticle) {
  const ParticleTankRun& r = particle_ppe();
  std::printf(
      "particle PPE, still water after %llu steps: RMS of p - rho g (z_s - z) over rho g z_s %.2e (worst over the "
      "run %.2e), largest |p / (rho g (z_s - z)) - 1| below l0/2 %.2e; against rho g d from the mean level: RMS "
      "%.3f %%, largest below one spacing %.1f %% at d = %.3f m; largest kinetic energy %.2e J/m\n",
      static_cast<unsigned long long>(r.tank.steps), r.surface.rms, r.worst_surface_rms, r.surface.worst,
      100 * r.tank.end.rms, 100 * r.tank.end.worst, r.tank.end.worst_depth, r.max_kinetic);
  EXPECT_GE(r.tank.steps, 1000u);
  EXPECT_LT(r.worst_surface_rms, 1e-9);  // exact on the lattice at rest (measured 1e-14)
  EXPECT_LT(r.surface.worst, 1e-9);
  EXPECT_LT(r.tank.end.rms, 0.03);  // the l0/2 offset of the surface: (l0/2)/H = 2.5 %
  EXPECT_LT(r.max_kinetic, 1e-12);
}

TEST(VerificationIsphParticlePpeStillWater, WaterLevelStaysConstant) {
  const TankRun& r = particle_ppe().tank;
  std::printf("particle PPE, still water level: %.5f m at the start, %.5f to %.5f m over the run\n", r.level0,
              r.level_min, r.level_max);
  EXPECT_LT((r.level_max - r.level0) / r.level0, 1e-4);
  EXPECT_LT((r.level0 - r.level_min) / r.level0, 1e-4);
}
