// Still water through a porous block with vertical faces (cases/porous_block_still_water.toml at
// l0 = 10 mm): once settled, the pressure is hydrostatic inside the block and beside it, and particles
// stay near their side of the block's faces. The faces are not still: the particles next to them move
// and some pass a face by about a spacing (docs/verification-porous-zones.md, "Still water through a porous block"),
// so that the tolerances are those measured, with a margin, not the still-water tank's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "case_runner.hpp"
#include "observers/diagnostics.hpp"
#include "observers/water_level.hpp"

namespace {

constexpr double g = 9.81, rho0 = 1000.0, settle = 1.0, face0 = 0.145, face1 = 0.265;  // the field: zone_field_outline
const std::vector<double> probe_x{0.07, 0.2}, probe_z{0.05, 0.1, 0.15};                // beside and inside the block

bool in_block(double x) { return x > face0 && x < face1; }

struct PorousBlock {
  std::vector<double> p_sum = std::vector<double>(6, 0.0), d_sum = std::vector<double>(6, 0.0);
  int samples = 0;
  std::map<std::uint32_t, bool> started_inside;  // by particle id
  std::size_t crossed = 0, largest_crossing_count = 0;
  double deepest = 0.0;  // the farthest a particle got past a face onto the other side, m
  double max_density_variation = 0.0;
};

const PorousBlock& result() {
  static const PorousBlock r = [] {
    PorousBlock b;
    gs::testing::run_case("porous_block_still_water.toml", {"numerics.end_time=2.0"}, [&](const gs::SimState& s) {
      const auto& ps = s.particles;
      std::size_t crossed = 0;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != gs::Kind::Fluid) continue;
        const auto [it, first] = b.started_inside.try_emplace(ps.id[i], in_block(ps.x[i]));
        if (!first && it->second != in_block(ps.x[i])) {
          ++crossed;
          b.deepest = std::max(b.deepest, std::min(std::abs(ps.x[i] - face0), std::abs(ps.x[i] - face1)));
        }
      }
      b.largest_crossing_count = std::max(b.largest_crossing_count, crossed);
      b.crossed = crossed;
      if (s.time < settle) return;
      for (std::size_t a = 0; a < probe_x.size(); ++a) {
        const double level = gs::water_level(s, probe_x[a], 0.0);
        for (std::size_t k = 0; k < probe_z.size(); ++k) {
          b.p_sum[3 * a + k] += gs::probe_pressure(s, probe_x[a], probe_z[k]);
          b.d_sum[3 * a + k] += level - probe_z[k];
        }
      }
      ++b.samples;
      b.max_density_variation = std::max(b.max_density_variation, gs::measure(s).max_density_variation);
    });
    return b;
  }();
  return r;
}

}  // namespace

// Time-averaged over 1 s after settling, the pressure at depths 0.05 to 0.15 m is rho g d within 3 %
// (the still-water tank holds 2 %), in the block (x = 0.2 m) and beside it (x = 0.07 m).
TEST(VerificationPorousBlock, PressureIsHydrostaticWithinThreePercentInsideAndBesideTheBlock) {
  const auto& r = result();
  ASSERT_GT(r.samples, 50);
  for (std::size_t a = 0; a < probe_x.size(); ++a)
    for (std::size_t k = 0; k < probe_z.size(); ++k) {
      const double p = r.p_sum[3 * a + k] / r.samples, d = r.d_sum[3 * a + k] / r.samples;
      std::printf("porous block: x = %.2f m, depth %.4f m, mean p / (rho g d) = %.4f\n", probe_x[a], d,
                  p / (rho0 * g * d));
      EXPECT_NEAR(p / (rho0 * g * d), 1.0, 0.03) << "probe at x = " << probe_x[a] << ", z = " << probe_z[k];
    }
}

// Over 2 s no fluid particle gets farther than two and a half spacings past a face of the block.
TEST(VerificationPorousBlock, NoParticlePassesAFaceByMoreThanTwoAndAHalfSpacings) {
  const auto& r = result();
  std::printf("porous block: most particles across a face at once %zu, at the end %zu, the farthest %.4f m\n",
              r.largest_crossing_count, r.crossed, r.deepest);
  EXPECT_LT(r.deepest, 0.025);
}

TEST(VerificationPorousBlock, DensityVariesLessThanOnePercent) { EXPECT_LT(result().max_density_variation, 0.01); }
