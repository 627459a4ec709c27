// Whether a run's physical inputs are one of the paper's Table 1 tests: only then may its report carry the
// paper's figures and the experiment's depth.
#include <gtest/gtest.h>

#include <string>

#include "analysis/paper_cases.hpp"
#include "case/case_schema.hpp"
#include "case_runner.hpp"

namespace {

gs::config::CaseFile load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return gs::config::CaseFile::load(gs::testing::case_path(name), gs::case_schema(), overrides);
}

}  // namespace

TEST(AnalysisPaperCase, EachShippedPaperCaseIsItsTable1Test) {
  const std::pair<const char*, const char*> cases[] = {
      {"b1_q90.toml", "B1-Q90"}, {"b1_q120.toml", "B1-Q120"}, {"b1_q150.toml", "B1-Q150"}, {"b1_q180.toml", "B1-Q180"},
      {"b2_q90.toml", "B2-Q90"}, {"b2_q150.toml", "B2-Q150"}, {"b2_q220.toml", "B2-Q220"}, {"b2_q250.toml", "B2-Q250"}};
  for (const auto& [file, test] : cases) {
    const auto match = gs::matching_paper_case(gs::physical_inputs(load(file)));
    ASSERT_TRUE(match.has_value()) << file;
    EXPECT_EQ(match->test, test) << file;
  }
}

TEST(AnalysisPaperCase, AChangedDischargeAndWaterSurfaceIsNoPaperTest) {
  EXPECT_FALSE(gs::matching_paper_case(
      gs::physical_inputs(load("b1_q90.toml", {"flow.discharge=0.1", "flow.water_surface=0.2273"}))));
}

TEST(AnalysisPaperCase, EachInputOutsideItsToleranceIsNoPaperTest) {
  // Just inside and just outside each tolerance of B1-Q90 (z_t 36.6 mm, z_c 87.6 mm, z_ws 217 mm, Q 90 l/s
  // over 0.90 m, S0 0.0027).
  const double level = gs::paper_level_tolerance, rel = gs::paper_relative_tolerance;
  auto is_b1_q90 = [](const std::string& key, double value) {
    const auto m =
        gs::matching_paper_case(gs::physical_inputs(load("b1_q90.toml", {key + "=" + std::to_string(value)})));
    return m && m->test == "B1-Q90";
  };
  EXPECT_TRUE(is_b1_q90("flow.water_surface", 0.217 + 0.9 * level));
  EXPECT_FALSE(is_b1_q90("flow.water_surface", 0.217 + 1.1 * level));
  EXPECT_TRUE(is_b1_q90("bed.trough", 0.0366 - 0.9 * level));
  EXPECT_FALSE(is_b1_q90("bed.trough", 0.0366 - 1.1 * level));
  EXPECT_TRUE(is_b1_q90("bed.crest", 0.0876 + 0.9 * level));
  EXPECT_FALSE(is_b1_q90("bed.crest", 0.0876 + 1.1 * level));
  EXPECT_TRUE(is_b1_q90("flow.discharge", 0.090 * (1 + 0.9 * rel)));
  EXPECT_FALSE(is_b1_q90("flow.discharge", 0.090 * (1 + 1.1 * rel)));
  EXPECT_FALSE(is_b1_q90("flow.flume_width", 0.90 * (1 + 1.1 * rel)));
  EXPECT_TRUE(is_b1_q90("fluid.bed_slope", 0.0027 * (1 - 0.9 * rel)));
  EXPECT_FALSE(is_b1_q90("fluid.bed_slope", 0.0027 * (1 - 1.1 * rel)));
}
