// Checks across several case parameters are reported like the schema's: at the key, with the line.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "built_schemes.hpp"
#include "case/case_schema.hpp"
#include "case/setup.hpp"

namespace {

const std::string dam_break =
    "[case]\nname = \"db\"\n"
    "[geometry]\ntype = \"dam_break\"\ncolumn_width = 0.05\ncolumn_height = 0.1\ntank_length = 0.3\ntank_height = "
    "0.15\n"
    "[numerics]\nparticle_spacing = 0.005\nend_time = 0.1\n"
    "[output]\nsnapshot_interval = 0.05\n";

std::vector<gs::config::Diagnostic> errors_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const auto c = gs::config::CaseFile::parse(text, "db.toml", gs::case_schema(), overrides);
  try {
    gs::set_up(c);
  } catch (const gs::config::CaseError& e) {
    return e.diagnostics;
  }
  return {};
}

}  // namespace

TEST(CaseSetup, ConsistentCaseSetsUp) { EXPECT_TRUE(errors_of(dam_break).empty()); }

TEST(CaseSetup, LengthOffTheLatticeNamesKeyAndLine) {
  const auto e = errors_of(dam_break, {});
  const auto bad = errors_of(std::string(dam_break).replace(dam_break.find("0.05\n"), 5, "0.052\n"));
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].key, "geometry.column_width");
  EXPECT_EQ(bad[0].line, 5);
  EXPECT_NE(bad[0].message.find("nearest: 0.05 m or 0.055 m"), std::string::npos) << bad[0].message;
}

TEST(CaseSetup, TooFewWallLayersForTheSupportIsAnError) {
  const auto e = errors_of(dam_break, {"geometry.wall_layers=2"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.wall_layers");
  EXPECT_NE(e[0].message.find("at least 3"), std::string::npos) << e[0].message;
}

TEST(CaseSetup, TankLowerThanTheColumnIsAnError) {
  const auto e = errors_of(dam_break, {"geometry.tank_height=0.08"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.tank_height");
}

TEST(CaseSetup, ParticleCountBeyondMemoryIsAnErrorNotACrash) {
  const auto e =
      errors_of(dam_break, {"numerics.particle_spacing=1e-6", "geometry.column_width=0.05",
                            "geometry.column_height=0.1", "geometry.tank_length=0.3", "geometry.tank_height=0.15"});
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e.back().key, "numerics.particle_spacing");
}

// Gravity as a vector: a bed slope S0 tilts it downstream, keeping its magnitude; body_force adds to it.
TEST(CaseSetup, BedSlopeTiltsGravity) {
  const auto c = gs::config::CaseFile::parse(dam_break, "db.toml", gs::case_schema(),
                                             {"fluid.bed_slope=0.0027", "fluid.body_force=[0.5, 0.0]"});
  const auto f = gs::fluid_properties(c);
  const double n = std::sqrt(1.0 + 0.0027 * 0.0027);
  EXPECT_NEAR(f.gx, 9.81 * 0.0027 / n + 0.5, 1e-12);
  EXPECT_NEAR(f.gz, -9.81 / n, 1e-12);
  EXPECT_NEAR(std::hypot(f.gx - 0.5, f.gz), 9.81, 1e-12);
}

TEST(CaseSetup, HydrostaticSplitWithoutItsLevelIsAnError) {
  const auto e = errors_of(dam_break, {"wcsph.hydrostatic_split=true"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "wcsph.hydrostatic_split");
  EXPECT_TRUE(errors_of(dam_break, {"wcsph.hydrostatic_split=true", "wcsph.hydrostatic_split_level=0.1"}).empty());
}

// Bed particles space out to l0/sqrt(phi0); with their smoothing length scaled to match, a fluid
// particle by the wall reaches (1 + 1/sqrt(phi0)) h: 3.6 l0 at phi0 = 0.25, so four wall layers.
TEST(CaseSetup, ScaledSmoothingInAPorousMediumAsksForTheWallLayersItReaches) {
  const std::string box =
      "[case]\nname = \"box\"\n"
      "[geometry]\ntype = \"porous_box\"\nchannel_height = 0.2\nchannel_length = 0.1\n"
      "[bed]\nporosity = 0.25\ngrain_size = 0.02\n"
      "[fluid]\ngravity = 0.0\nbody_force = [0.026, 0.0]\n"
      "[numerics]\nparticle_spacing = 0.005\nend_time = 0.1\n[output]\nsnapshot_interval = 0.05\n";
  const auto e = errors_of(box);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.wall_layers");
  EXPECT_NE(e[0].message.find("at least 4"), std::string::npos) << e[0].message;
  EXPECT_TRUE(errors_of(box, {"geometry.wall_layers=4"}).empty());
  EXPECT_TRUE(errors_of(box, {"numerics.smoothing_in_porous_media=\"fixed\""}).empty());
}

namespace {
const std::string standing_wave =
    "[case]\nname = \"sw\"\n"
    "[geometry]\ntype = \"standing_wave\"\ntank_length = 1.0\nmean_depth = 0.5\nwave_amplitude = 0.025\n"
    "tank_height = 0.6\n"
    "[numerics]\nparticle_spacing = 0.02\nend_time = 0.1\n"
    "[output]\nsnapshot_interval = 0.05\n";
}  // namespace

// Every column's surface lies at H + A cos(pi x / L): its n rows spaced eta / (n + 1/2), its mass rho0 l0 eta n /
// (n + 1/2), pressure hydrostatic below eta, at rest.
TEST(CaseSetup, StandingWaveColumnsEndAtTheCosineSurface) {
  const auto c = gs::config::CaseFile::parse(standing_wave, "sw.toml", gs::case_schema());
  const auto s = gs::set_up(c);
  const auto& ps = s.state->particles;
  const int rows = 25;
  double top_left = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    mass += ps.m[i];
    EXPECT_EQ(ps.u[i], 0.0);
    const double eta = 0.5 + 0.025 * std::cos(std::numbers::pi * ps.x[i]);
    EXPECT_NEAR(ps.p[i], 1000.0 * 9.81 * (eta - ps.z[i]), 1e-9);
    if (std::abs(ps.x[i] - 0.02) < 1e-12) top_left = std::max(top_left, ps.z[i]);
  }
  EXPECT_EQ(ps.count(gs::Kind::Fluid), 49u * rows);
  const double eta_left = 0.5 + 0.025 * std::cos(std::numbers::pi * 0.02);
  EXPECT_NEAR(top_left, eta_left * rows / (rows + 0.5), 1e-12);
  EXPECT_NEAR(mass, 1000.0 * 0.02 * 49 * 0.5 * rows / (rows + 0.5), 1e-6);  // the cosines cancel over the columns
}

TEST(CaseSetup, StandingWaveAmplitudeAndTankHeightAreChecked) {
  const auto big = errors_of(standing_wave, {"geometry.wave_amplitude=0.3"});
  ASSERT_EQ(big.size(), 1u);
  EXPECT_EQ(big[0].key, "geometry.wave_amplitude");
  const auto low = errors_of(standing_wave, {"geometry.tank_height=0.52"});
  ASSERT_EQ(low.size(), 1u);
  EXPECT_EQ(low[0].key, "geometry.tank_height");
  EXPECT_NE(low[0].message.find("crest"), std::string::npos) << low[0].message;
  const auto shallow = errors_of(standing_wave, {"geometry.mean_depth=0.035", "geometry.wave_amplitude=0.01"});
  ASSERT_EQ(shallow.size(), 1u);
  EXPECT_EQ(shallow[0].key, "geometry.mean_depth");
}

// The particle pressure equation over a bed runs, but without optimised shifting set-up says that its
// shear flow does not hold (docs/model-choices.md); with shifting, or with the mesh equation, no warning.
TEST(CaseSetup, ParticlePressureEquationWithoutShiftingIsWarnedAbout) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();
  auto warned = [](const char* equation, const char* shifting) {
    const auto c =
        gs::config::CaseFile::load(std::string(GRAVELSPH_SOURCE_DIR) + "/cases/b1_q90_uniform.toml", gs::case_schema(),
                                   {"numerics.scheme=\"isph\"", "numerics.particle_spacing=0.01",
                                    std::string("isph.pressure_equation=\"") + equation + "\"",
                                    std::string("shifting.type=\"") + shifting + "\""});
    bool found = false;
    for (const auto& w : gs::set_up(c).warnings) found = found || w.find("lose their order") != std::string::npos;
    return found;
  };
  EXPECT_TRUE(warned("particle", "none"));
  EXPECT_TRUE(warned("particle", "fickian"));
  EXPECT_FALSE(warned("particle", "optimised"));
  EXPECT_FALSE(warned("mesh", "none"));
}

// What `run` would refuse before its first step, set-up refuses, so that `check` does too.
TEST(CaseSetup, CaseNameMustNameAFolderInsideRuns) {
  for (const char* name : {"../../escaped", "/tmp/abs", "a b", ".."}) {
    const auto e = errors_of(dam_break, {fmt::format("case.name=\"{}\"", name)});
    ASSERT_EQ(e.size(), 1u) << name;
    EXPECT_EQ(e[0].key, "case.name");
    EXPECT_NE(e[0].message.find("cannot name the run folder"), std::string::npos) << e[0].message;
  }
}

TEST(CaseSetup, PeriodicBoxShorterThanThreeSearchRadiiIsAnError) {
  const std::string tg =
      "[case]\nname = \"tg\"\n[geometry]\ntype = \"taylor_green\"\nbox_length = 0.05\n"
      "[numerics]\nparticle_spacing = 0.01\nend_time = 0.1\n[output]\nsnapshot_interval = 0.05\n";
  const auto e = errors_of(tg);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.box_length");
  EXPECT_NE(e[0].message.find("shorter than three neighbour-search radii"), std::string::npos) << e[0].message;
}

TEST(CaseSetup, ProbeOutsideTheDomainIsAnError) {
  const auto e = errors_of(dam_break, {"output.probes=[[0.1, 0.01], [5.0, 0.01]]"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "output.probes");
  EXPECT_NE(e[0].message.find("point 2 (x, z) = (5, 0.01) m lies outside the domain"), std::string::npos)
      << e[0].message;
}

namespace {

bool warned_about(const std::vector<std::string>& settings, const std::string& words) {
  std::vector<std::string> overrides{"numerics.particle_spacing=0.02"};
  overrides.insert(overrides.end(), settings.begin(), settings.end());
  const auto c = gs::config::CaseFile::load(std::string(GRAVELSPH_SOURCE_DIR) + "/cases/b1_q90.toml", gs::case_schema(),
                                            overrides);
  for (const auto& w : gs::set_up(c).warnings)
    if (w.find(words) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(CaseSetup, EndTimeBeforeTheAnalysisWindowIsWarnedAbout) {
  EXPECT_TRUE(warned_about({"numerics.end_time=20"}, "before the analysis window"));
  EXPECT_TRUE(warned_about({"numerics.end_time=40"}, "before the end of the analysis window"));
  EXPECT_FALSE(warned_about({"numerics.end_time=45"}, "analysis window"));
  EXPECT_FALSE(
      warned_about({"numerics.end_time=20", "analysis.window_start=10", "analysis.window_end=20"}, "analysis window"));
}

TEST(CaseSetup, EndTimeBeforeTheOutletSpinUpEndsIsWarnedAbout) {
  EXPECT_TRUE(warned_about({"numerics.end_time=20"}, "before the outlet's spin-up ends"));
  EXPECT_FALSE(warned_about({"numerics.end_time=30"}, "spin-up"));
  EXPECT_FALSE(warned_about({"numerics.end_time=20", "outflow.control=\"fixed\""}, "spin-up"));
}
