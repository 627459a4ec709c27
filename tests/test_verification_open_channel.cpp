// The open channel of case B1-Q90 (cases/b1_q90.toml at l0 = 20 mm) with the porous inflow and the imaginary-wall
// outflow. WCSPH runs 35 s and is analysed over 30-35 s, after its outlet wall has frozen (outflow.spin_up): the
// flow is steady within the block-to-block spread of this resolution's realisations, the discharge through the
// measuring section X_m is the inflow's q = Q / B_w within 5 %, and the fluid mass held equals the mass at the
// start plus what came in less what went out, to round-off, at every diagnostics time. The incompressible scheme
// runs 25 s, analysed over 20-25 s: steady and uniform by the paper's 2 %, its pressure noise at most a fifth of WCSPH's (at this coarse
// resolution), and its automatic wall makes the surface parallel to the bed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "built_schemes.hpp"
#include "analysis/open_channel_analysis.hpp"
#include "case_runner.hpp"

namespace {

namespace fs = std::filesystem;

struct OpenChannelRun {
  fs::path dir;
  gs::OpenChannelAnalysis analysis;
  double worst_balance = 0.0;  // largest |mass balance| over the fluid mass
  double last_in = 0.0, last_out = 0.0, last_back = 0.0;
};

OpenChannelRun run_channel(const std::string& scheme, double end_time) {
  OpenChannelRun out;
  out.dir = fs::temp_directory_path() / ("gravelsph_verification_open_channel_" + scheme);  // replaced next time
  fs::remove_all(out.dir);
  fs::create_directories(out.dir);
  const std::vector<std::string> overrides{"numerics.particle_spacing=0.02",
                                           "numerics.end_time=" + std::to_string(end_time),
                                           "analysis.window_start=" + std::to_string(end_time - 5.0),
                                           "analysis.window_end=" + std::to_string(end_time),
                                           "output.diagnostics_interval=0.1",
                                           "numerics.scheme=\"" + scheme + "\""};
  const auto c = gs::config::CaseFile::load(gs::testing::case_path("b1_q90.toml"), gs::case_schema(), overrides);
  std::ofstream(out.dir / "resolved.toml") << c.resolved_toml();
  auto s = gs::set_up(c);
  gs::io::Log log;
  log.silence();
  gs::OutputPlan plan = s.output;
  plan.dir = out.dir;
  gs::Runner runner(*s.state, *s.scheme, plan, log);
  for (auto& o : s.observers) runner.add_observer(std::move(o));
  runner.run(s.end_time, false);
  out.analysis = gs::analyse_open_channel(out.dir, {});
  // The bookkeeping of every row of open_channel.csv.
  std::ifstream csv(out.dir / "open_channel.csv");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    out.worst_balance = std::max(out.worst_balance, std::abs(v[7]) / v[6]);
    out.last_in = v[2];
    out.last_out = v[4];
    out.last_back = v[5];
  }
  return out;
}

const OpenChannelRun& channel() {
  static const OpenChannelRun r = run_channel("wcsph", 35.0);
  return r;
}

const OpenChannelRun& isph_channel() {
  static const OpenChannelRun r = run_channel("isph", 25.0);
  return r;
}

// The window opens 5 s after the outlet wall froze, so that it holds one outlet. At 20 mm the 5 s block
// means of WCSPH's realisations of this case (the CFL moved by 1e-4) still wander by more than the paper's
// 2 %, so that its verdict is one of chance: the test bounds the last changes above the spread of those
// realisations (docs/verification.md, "Open channel B1-Q90"), and ISPH's flow is held to the 2 % below.
TEST(VerificationOpenChannel, SettlesWithinTheSpreadOfItsRealisationsOnceTheOutletWallFreezes) {
  const auto& a = channel().analysis;
  std::printf("steady from t = %.3g s; last 5 s changes: depth %.3g %%, depth-averaged velocity %.3g %%; H_ow %.4f m\n",
              a.steady_from, 100 * a.depth_change, 100 * a.velocity_change, a.wall_height);
  EXPECT_TRUE(a.outlet.settled);
  EXPECT_LT(a.depth_change, 0.06);
  EXPECT_LT(a.velocity_change, 0.06);
}

TEST(VerificationOpenChannel, DischargeThroughTheMeasuringSectionIsTheInflows) {
  const auto& a = channel().analysis;
  std::printf("q at X_m = %.5f m^2/s against q = %.5f m^2/s (%+.2f %%); depth %.4f m, H_ow %.4f m\n", a.discharge_x_m,
              a.discharge_in, 100 * a.discharge_error, a.depth, a.wall_height);
  EXPECT_LT(std::abs(a.discharge_error), 0.05);
}

TEST(VerificationOpenChannel, MassHeldIsMassInLessMassOutToRoundOff) {
  const auto& r = channel();
  std::printf("mass in %.4g, out %.4g, back through the inlet %.4g kg/m; largest |balance| / mass %.3g\n", r.last_in,
              r.last_out, r.last_back, r.worst_balance);
  EXPECT_GT(r.last_in, 100.0) << "the inflow fed the channel";
  EXPECT_GT(r.last_out, 100.0) << "water left past the imaginary wall";
  EXPECT_LT(r.worst_balance, 1e-12);
}

TEST(VerificationOpenChannel, AnalysisWritesItsFiles) {
  const auto& r = channel();
  gs::write_open_channel_analysis(r.dir, r.analysis);
  for (const char* f : {"summary.toml", "profiles.csv", "series.csv"})
    EXPECT_TRUE(fs::exists(r.dir / "analysis" / f)) << f;
  EXPECT_TRUE(r.analysis.log_law_ok) << r.analysis.fit_message;
}

}  // namespace

namespace {

TEST(VerificationOpenChannel, IsphReachesASteadyUniformState) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  const auto& a = isph_channel().analysis;
  std::printf("steady from t = %.3g s; last changes: depth %.3g %%, velocity %.3g %%; uniformity %.3g %%\n",
              a.steady_from, 100 * a.depth_change, 100 * a.velocity_change, 100 * a.uniformity);
  EXPECT_TRUE(a.flow_steady);  // the series; this case's window starts before the outlet's latest freeze
  EXPECT_LT(a.uniformity, 0.02);
}

TEST(VerificationOpenChannel, IsphDischargeAndMassBalance) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  const auto& r = isph_channel();
  std::printf("q at X_m = %.5f m^2/s (%+.2f %%); depth %.4f m, H_ow %.4f m; largest |balance| / mass %.3g\n",
              r.analysis.discharge_x_m, 100 * r.analysis.discharge_error, r.analysis.depth, r.analysis.wall_height,
              r.worst_balance);
  EXPECT_LT(std::abs(r.analysis.discharge_error), 0.05);
  EXPECT_LT(r.worst_balance, 1e-12);
}

// The automatic wall height adjusts until the surface over the measuring zone is parallel to
// the bed. In the model's frame the bed is level, so the surface's slope must be small against the bed slope S0
// itself: within S0 of level (the surface falls less over the zone than the bed does).
TEST(VerificationOpenChannel, IsphAutomaticWallMakesTheSurfaceParallelToTheBed) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  const auto& a = isph_channel().analysis;
  std::printf("surface falls %.2f mm over the zone: slope %.3g, bed slope %.3g; H_ow %.4f m\n", 1e3 * a.surface_fall,
              a.surface_slope, a.bed_slope, a.wall_height);
  EXPECT_GT(a.bed_slope, 0.0);
  EXPECT_LT(std::abs(a.surface_slope), a.bed_slope);
}

TEST(VerificationOpenChannel, IsphPressureNoiseIsAtMostAFifthOfWcsphs) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  const auto& i = isph_channel().analysis;
  const auto& w = channel().analysis;
  std::printf(
      "pressure noise: ISPH %.3g %%, WCSPH %.3g %% of rho g (z_ws - z_b); velocity scatter: ISPH %.3g, "
      "WCSPH %.3g u*\n",
      100 * i.pressure_noise, 100 * w.pressure_noise, i.velocity_scatter, w.velocity_scatter);
  EXPECT_LT(i.pressure_noise, 0.2 * w.pressure_noise);
  EXPECT_LT(i.velocity_scatter, w.velocity_scatter);
}

}  // namespace
