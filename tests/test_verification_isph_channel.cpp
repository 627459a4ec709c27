// The uniform porous channel over bed B1 (cases/b1_q90_uniform.toml at l0 = 7.5 mm, periodic in x)
// with the incompressible scheme: once steady, the time-averaged velocity profile and the free-flow
// total shear stress against the column model, which solves the same closures' steady balance. The
// figures are in docs/verification.md, "Uniform channel over bed B1". The mesh equation starts from rest; the particle
// equation with optimised shifting starts from the column model's profile, which takes it to
// its steady state in a third of the time.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "observers/channel_profile.hpp"
#include "case/bed_setup.hpp"
#include "case_runner.hpp"

namespace {

constexpr double l0 = 0.0075;

struct ChannelRun {
  gs::ChannelProfile profile;
  gs::ColumnComparison comparison;
  double column_surface_velocity = 0.0;
};

// Runs the case with `overrides` and averages it from `average_from` on.
ChannelRun run_channel(const char* label, const std::vector<std::string>& overrides, double average_from) {
  const auto c =
      gs::config::CaseFile::load(gs::testing::case_path("b1_q90_uniform.toml"), gs::case_schema(), overrides);
  const double trough = c.real("bed.trough"), z_b = trough - c.real("bed.porous_thickness");
  const double z_ws = c.real("flow.water_surface"), s0 = c.real("fluid.bed_slope");
  gs::ChannelAverager averager(z_b, z_ws + 0.05, l0, c.real("fluid.density"), trough,
                               c.real("geometry.channel_length"));
  std::vector<gs::io::ScalarField> fields;
  gs::testing::run_case("b1_q90_uniform.toml", overrides, [&](const gs::SimState& s, gs::StepDriver& driver) {
    if (s.time < average_from) return;
    fields.clear();
    driver.snapshot_fields(s, fields);
    std::span<const double> modelled;
    for (const auto& f : fields)
      if (f.name == "modelled_shear_stress") modelled = f.values;
    averager.add(s.particles, modelled);
  });
  ChannelRun run;
  run.profile = averager.result();
  const gs::ColumnProfile column = gs::solve_column(gs::column_input(c, gs::bed_closures(c)));
  run.column_surface_velocity = column.u.back();
  const double rho_g_s0 = c.real("fluid.density") * c.real("fluid.gravity") * s0 / std::sqrt(1.0 + s0 * s0);
  run.comparison = gs::compare_with_column(run.profile, column, rho_g_s0, c.real("bed.crest"));
  std::printf(
      "%s, l0 = 7.5 mm, %d samples from t = %.0f s: surface %.4f m; u RMS %.2f %% of the column's "
      "surface velocity %.3f m/s; free-flow total stress within %.1f %% (RMS %.1f %%)\n",
      label, run.profile.samples, average_from, run.profile.z_ws, 100.0 * run.comparison.rms_u,
      run.column_surface_velocity, 100.0 * run.comparison.stress_max, 100.0 * run.comparison.stress_rms);
  return run;
}

const ChannelRun& channel() {
  static const ChannelRun r = run_channel("isph channel",
                                          {"numerics.scheme=\"isph\"", "numerics.particle_spacing=0.0075",
                                           "numerics.end_time=80", "output.diagnostics_interval=0.25"},
                                          60.0);
  return r;
}

const ChannelRun& particle_channel() {
  static const ChannelRun r =
      run_channel("isph channel, particle equation with optimised shifting",
                  {"numerics.scheme=\"isph\"", "isph.pressure_equation=\"particle\"", "shifting.type=\"optimised\"",
                   "flow.initial_velocity=\"column\"", "numerics.particle_spacing=0.0075", "numerics.end_time=30",
                   "output.diagnostics_interval=0.25"},
                  15.0);
  return r;
}

}  // namespace

TEST(VerificationIsphChannel, VelocityProfileFollowsTheColumnModel) {
  ASSERT_GT(channel().profile.samples, 50);
  EXPECT_LT(channel().comparison.rms_u, 0.05);
}

// The largest deviation lies just above the crest.
TEST(VerificationIsphChannel, TotalShearStressFollowsTheSlopeInTheFreeFlow) {
  EXPECT_LT(channel().comparison.stress_rms, 0.05);
  EXPECT_LT(channel().comparison.stress_max, 0.08);
}

// Without shifting the particle equation's channel collapses after about 7 s (docs/model-choices.md).
// It follows the column model closer than the mesh equation at this spacing, hence tighter bounds.
TEST(VerificationParticlePpeChannel, WithOptimisedShiftingItFollowsTheColumnModel) {
  ASSERT_GT(particle_channel().profile.samples, 50);
  EXPECT_LT(particle_channel().comparison.rms_u, 0.035);
  EXPECT_LT(particle_channel().comparison.stress_rms, 0.05);
  EXPECT_LT(particle_channel().comparison.stress_max, 0.07);
}
