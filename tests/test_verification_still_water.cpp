// Still water in a tank (cases/still_water.toml at l0 = 10 mm): once settled, the pressure is
// hydrostatic and no particle crosses a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "case_runner.hpp"
#include "observers/diagnostics.hpp"
#include "observers/water_level.hpp"

namespace {

constexpr double L = 0.4, g = 9.81, rho0 = 1000.0, settle = 1.0;
const std::vector<double> probe_z{0.05, 0.1, 0.15};

struct StillWater {
  std::vector<double> p_sum = std::vector<double>(3, 0.0), d_sum = std::vector<double>(3, 0.0);
  int samples = 0;
  double worst_instant = 0.0;  // largest instantaneous |p - rho g d| / (rho g d) after settling
  bool penetrated = false;
  std::string where;
  double max_density_variation = 0.0, max_wall_density_variation = 0.0;
};

const StillWater& result() {
  static const StillWater r = [] {
    StillWater w;
    gs::testing::run_case(
        "still_water.toml", {"numerics.particle_spacing=0.01", "numerics.end_time=2.0"}, [&](const gs::SimState& s) {
          const auto& ps = s.particles;
          for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != gs::Kind::Fluid) continue;
            if (ps.x[i] < 0.0 || ps.x[i] > L || ps.z[i] < 0.0) {
              w.penetrated = true;
              w.where = "particle at (" + std::to_string(ps.x[i]) + ", " + std::to_string(ps.z[i]) + ")";
            }
          }
          if (s.time < settle) return;
          const double level = gs::water_level(s, 0.5 * L, 0.0);
          for (std::size_t k = 0; k < probe_z.size(); ++k) {
            const double p = gs::probe_pressure(s, 0.5 * L, probe_z[k]);
            const double d = level - probe_z[k];
            w.p_sum[k] += p;
            w.d_sum[k] += d;
            w.worst_instant = std::max(w.worst_instant, std::abs(p / (rho0 * g * d) - 1.0));
          }
          ++w.samples;
          const gs::Diagnostics d = gs::measure(s);
          w.max_density_variation = std::max(w.max_density_variation, d.max_density_variation);
          w.max_wall_density_variation = std::max(w.max_wall_density_variation, d.max_wall_density_variation);
        });
    return w;
  }();
  return r;
}

}  // namespace

// Time-averaged over 1 s after settling, probe pressure at depths 0.05 to 0.15 m is rho g d within 2 %.
TEST(VerificationStillWater, PressureIsHydrostaticAwayFromWalls) {
  const auto& r = result();
  ASSERT_GT(r.samples, 50);
  for (std::size_t k = 0; k < probe_z.size(); ++k) {
    const double p = r.p_sum[k] / r.samples, d = r.d_sum[k] / r.samples;
    std::printf("still water: depth %.4f m, mean p / (rho g d) = %.4f\n", d, p / (rho0 * g * d));
    EXPECT_NEAR(p / (rho0 * g * d), 1.0, 0.02) << "probe at z = " << probe_z[k] << " m, depth " << d << " m";
  }
  std::printf(
      "still water: largest instantaneous deviation from rho g d after settling %.2f %%, "
      "largest density variation %.3f %%\n",
      100.0 * r.worst_instant, 100.0 * r.max_density_variation);
}

TEST(VerificationStillWater, NoFluidParticleCrossesAWall) {
  const auto& r = result();
  EXPECT_FALSE(r.penetrated) << r.where;
}

// The speed of sound of the case keeps density variations under 1 %.
TEST(VerificationStillWater, DensityVariesLessThanOnePercent) { EXPECT_LT(result().max_density_variation, 0.01); }

// The tank's wall particles carry the hydrostatic load as the fluid does: under 1 % as well.
TEST(VerificationStillWater, WallDensityVariesLessThanOnePercent) {
  EXPECT_LT(result().max_wall_density_variation, 0.01);
  std::printf("still water: largest density variation of a wall particle %.3f %%\n",
              100.0 * result().max_wall_density_variation);
}
