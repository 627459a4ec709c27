// 2D dam break of a column a wide and 2a high (cases/dam_break.toml at a/l0 = 20) against
// Martin & Moyce (1952), Tables 2 and 6, with both pressure schemes.
//
// The SPH surge front leads the experiment, by more before T = 2 than after, whatever the kernel,
// h/l0, c0 or viscosity (docs/verification.md lists the runs). Other
// numerical models lead Martin & Moyce the same way. The front is therefore held to 20 % over the
// whole table and to 10 % once the surge is established (T >= 2.3). The residual column height
// follows the experiment within a few per cent while the column drains (tau <= 2.45).
#include <gtest/gtest.h>

#include <cmath>

#include "observers/dam_break.hpp"
#include "observers/diagnostics.hpp"
#include "case_runner.hpp"
#include "reference_data.hpp"

namespace {

constexpr double a = 0.05715, g = 9.81;

struct History {
  std::vector<double> t, front, height;
  double mass0 = 0.0, mass_drift = 0.0;
  std::size_t count0 = 0, count = 0;
  std::size_t escaped = 0;  // fluid particles found outside the tank walls
};

History run(const std::string& scheme, const std::vector<std::string>& extra = {}) {
  History r;
  std::vector<std::string> overrides{"numerics.scheme=\"" + scheme + "\"", "numerics.particle_spacing=0.0028575",
                                     "numerics.end_time=0.19", "output.diagnostics_interval=0.001"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  gs::testing::run_case("dam_break.toml", overrides,
                        [&](const gs::SimState& s) {
                          const auto f = gs::dam_break_front(s);
                          r.t.push_back(s.time);
                          r.front.push_back(f.front);
                          r.height.push_back(f.column_height);
                          const auto d = gs::measure(s);
                          if (r.t.size() == 1) {
                            r.mass0 = d.fluid_mass;
                            r.count0 = d.fluid_count;
                          }
                          r.count = d.fluid_count;
                          r.mass_drift = std::max(r.mass_drift, std::abs(d.fluid_mass / r.mass0 - 1.0));
                          const auto& ps = s.particles;
                          for (std::size_t i = 0; i < ps.size(); ++i)
                            if (ps.kind[i] == gs::Kind::Fluid && (ps.x[i] < 0.0 || ps.x[i] > 5 * a || ps.z[i] < 0.0))
                              ++r.escaped;
                        });
  return r;
}

const History& wcsph() {
  static const History h = run("wcsph");
  return h;
}

const History& isph() {
  static const History h = run("isph");
  return h;
}

const History& isph_particle_ppe() {
  static const History h = run("isph", {"isph.pressure_equation=\"particle\"", "isph.error_compensation=true"});
  return h;
}

// Largest |error| of the front against Table 2 before and from T = 2.3.
struct FrontErrors {
  double early = 0.0, late = 0.0;
};

FrontErrors front_errors(const History& h, const char* scheme) {
  const auto mm = gs::testing::read_reference("martin_moyce_1952_table2_front_n2eq2_a2p25in.csv");
  std::vector<double> T, Z;
  for (std::size_t i = 0; i < h.t.size(); ++i) {
    T.push_back(h.t[i] * std::sqrt(2.0 * g / a));
    Z.push_back(h.front[i] / a);
  }
  EXPECT_GT(T.back(), mm[0].back()) << "the run must cover the table";
  FrontErrors e;
  for (std::size_t k = 1; k < mm[0].size(); ++k) {
    const double Tm = mm[0][k], Zm = mm[1][k], Zs = gs::testing::interpolate(T, Z, Tm);
    const double err = Zs / Zm - 1.0;
    std::printf("%s front: T = %.2f  Z_MM = %.2f  Z_SPH = %.3f  (%+.1f %%)\n", scheme, Tm, Zm, Zs, 100 * err);
    (Tm >= 2.3 ? e.late : e.early) = std::max(Tm >= 2.3 ? e.late : e.early, std::abs(err));
  }
  return e;
}

// Largest |error| of the residual column height against Table 6 while the column drains.
double height_error(const History& h, const char* scheme) {
  const auto mm = gs::testing::read_reference("martin_moyce_1952_table6_column_height_n2eq2_a2p25in.csv");
  std::vector<double> tau, H;
  for (std::size_t i = 0; i < h.t.size(); ++i) {
    tau.push_back(h.t[i] * std::sqrt(g / a));
    H.push_back(h.height[i] / (2 * a));
  }
  int checked = 0;
  double worst = 0.0;
  for (std::size_t k = 1; k < mm[0].size() && mm[0][k] <= 2.45; ++k) {
    const double tm = mm[0][k], Hm = mm[1][k], Hs = gs::testing::interpolate(tau, H, tm);
    std::printf("%s column: tau = %.2f  H_MM = %.2f  H_SPH = %.3f  (%+.1f %%)\n", scheme, tm, Hm, Hs,
                100 * (Hs / Hm - 1));
    worst = std::max(worst, std::abs(Hs / Hm - 1.0));
    ++checked;
  }
  EXPECT_EQ(checked, 11);
  return worst;
}

}  // namespace

TEST(VerificationDamBreak, SurgeFrontFollowsMartinMoyce) {
  const FrontErrors e = front_errors(wcsph(), "wcsph");
  EXPECT_LT(e.early, 0.20);
  EXPECT_LT(e.late, 0.10);
}

TEST(VerificationDamBreak, ColumnHeightFollowsMartinMoyce) { EXPECT_LT(height_error(wcsph(), "wcsph"), 0.10); }

// Sum of fluid mass over the run; with no inflow or outflow nothing may be created or lost.
TEST(VerificationDamBreak, FluidMassConservedToRoundOff) {
  EXPECT_EQ(wcsph().count, wcsph().count0);
  EXPECT_LT(wcsph().mass_drift, 1e-13);
}

TEST(VerificationDamBreak, NoFluidParticleLeavesTheTank) { EXPECT_EQ(wcsph().escaped, 0u); }

// The incompressible scheme on the same dam break. Its front leads Martin & Moyce a little more than
// WCSPH's, and after T = 2.3 both exceed 10 % at a/l0 = 40: it is held to 12 % there
// (docs/verification.md).
TEST(VerificationIsphDamBreak, SurgeFrontFollowsMartinMoyce) {
  const FrontErrors e = front_errors(isph(), "isph");
  EXPECT_LT(e.early, 0.20);
  EXPECT_LT(e.late, 0.12);
}

TEST(VerificationIsphDamBreak, ColumnHeightFollowsMartinMoyce) { EXPECT_LT(height_error(isph(), "isph"), 0.10); }

TEST(VerificationIsphDamBreak, NoFluidParticleLeavesTheTank) { EXPECT_EQ(isph().escaped, 0u); }

// The incompressible scheme with the particle pressure equation (isph.pressure_equation = "particle")
// and its error-compensating source (isph.error_compensation = true), held to the mesh PPE's
// tolerances. With the defaults (no compensation) the front meets them too, but the column drains too
// fast from tau = 1.5 (docs/verification.md).
TEST(VerificationIsphParticlePpeDamBreak, SurgeFrontFollowsMartinMoyce) {
  const FrontErrors e = front_errors(isph_particle_ppe(), "isph particle PPE");
  EXPECT_LT(e.early, 0.20);
  EXPECT_LT(e.late, 0.12);
}

TEST(VerificationIsphParticlePpeDamBreak, ColumnHeightFollowsMartinMoyce) {
  EXPECT_LT(height_error(isph_particle_ppe(), "isph particle PPE"), 0.10);
}

TEST(VerificationIsphParticlePpeDamBreak, NoFluidParticleLeavesTheTank) { EXPECT_EQ(isph_particle_ppe().escaped, 0u); }
