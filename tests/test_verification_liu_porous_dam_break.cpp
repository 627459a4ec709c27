// Dam break through a porous dam of crushed rock (cases/liu1999_porous_dam_break.toml at l0 = 10 mm)
// against the free surface Liu et al. (1999) measured at t = 0.35, 0.75, 1.15, 1.55 and 1.95 s
// (data/reference/liu1999_lin1998_porous_dambreak_free_surface_olaflow.csv): the RMS vertical distance
// of the simulated surface (gs::water_level, the fluid fraction's 1/2 contour) from each measured
// profile, over the profile's points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "case_runner.hpp"
#include "observers/water_level.hpp"
#include "reference_data.hpp"

namespace {

constexpr double tank = 0.89, l0 = 0.01;
const std::vector<double> times{0.35, 0.75, 1.15, 1.55, 1.95};

struct Profiles {
  std::vector<double> rms = std::vector<double>(times.size(), -1.0);
};

Profiles run(const std::string& scheme) {
  const auto data = gs::testing::read_reference("liu1999_lin1998_porous_dambreak_free_surface_olaflow.csv");
  Profiles r;
  gs::testing::run_case(
      "liu1999_porous_dam_break.toml",
      {"numerics.scheme=\"" + scheme + "\"", "numerics.end_time=1.96", "output.diagnostics_interval=0.05"},
      [&](const gs::SimState& s) {
        for (std::size_t k = 0; k < times.size(); ++k) {
          if (r.rms[k] >= 0.0 || s.time < times[k] - 1e-9) continue;
          double sum = 0.0;
          int n = 0;
          for (std::size_t j = 0; j < data[0].size(); ++j) {
            if (std::abs(data[0][j] - times[k]) > 1e-6) continue;
            const double x = std::clamp(data[1][j], 1.5 * l0, tank - 1.5 * l0);
            const double e = gs::water_level(s, x, 0.0) - data[2][j];
            sum += e * e;
            ++n;
          }
          r.rms[k] = std::sqrt(sum / n);
        }
      });
  return r;
}

// Prints each time's error and checks it against the target (0.025 m).
void expect_within_target(const char* scheme, const Profiles& r) {
  for (std::size_t k = 0; k < times.size(); ++k) {
    std::printf("Liu et al. porous dam break, %s, l0 = 10 mm: t = %.2f s, RMS surface error %.4f m\n", scheme, times[k],
                r.rms[k]);
    ASSERT_GE(r.rms[k], 0.0) << "no state at t = " << times[k];
    EXPECT_LT(r.rms[k], 0.025) << "t = " << times[k] << " s";
  }
}

}  // namespace

// Within 0.025 m at every time: the target for this case, above what l0 = 10 mm gives with a margin
// (docs/verification-porous-zones.md).
TEST(VerificationLiuPorousDamBreak, WcsphFreeSurfaceFollowsTheMeasuredProfiles) {
  expect_within_target("WCSPH", run("wcsph"));
}

// The mesh projection of the incompressible scheme, whose mesh takes its porosity from the same
// particles: within 0.025 m at every time too.
TEST(VerificationIsphLiuPorousDamBreak, FreeSurfaceFollowsTheMeasuredProfiles) {
  expect_within_target("ISPH", run("isph"));
}
