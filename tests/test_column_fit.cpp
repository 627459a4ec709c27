// `gravelsph column CASE --fit KEY`: the value of one closure parameter at which the column model carries
// the case's discharge at its water surface.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "case/bed_setup.hpp"
#include "case/case_schema.hpp"
#include "case/column_fit.hpp"
#include "case/setup.hpp"
#include "case_runner.hpp"
#include "column/column_model.hpp"

namespace {

// The discharge the column model of the case carries with `key` set to `value`, at the case's z_ws.
double carried_with(const std::string& file, const std::string& key, double value) {
  const auto c = gs::config::CaseFile::load(file, gs::case_schema(), {key + "=" + fmt::format("{:.6g}", value)});
  const gs::BedClosures bed = gs::bed_closures(c);
  return gs::solve_column(gs::column_input(c, bed)).discharge;
}

void expect_fit_reproduces_the_discharge(const std::string& name, const std::string& key) {
  const std::string file = gs::testing::case_path(name);
  const gs::ColumnFitResult fit = gs::fit_column_parameter(file, {}, key);
  const auto c = gs::config::CaseFile::load(file, gs::case_schema());
  const double q = gs::case_unit_discharge(c);
  // The value as `column --fit` prints it (6 significant digits), put back into the case.
  EXPECT_NEAR(carried_with(file, key, fit.value) / q, 1.0, 1e-3) << name << " " << key << " = " << fit.value;
}

}  // namespace

TEST(ColumnFit, AFittedGrainSizePutBackIntoTheCaseCarriesItsDischarge) {
  expect_fit_reproduces_the_discharge("b1_q90.toml", "bed.grain_size");
  expect_fit_reproduces_the_discharge("b2_q250.toml", "bed.grain_size");
}

TEST(ColumnFit, AFittedDragCoefficientPutBackIntoTheCaseCarriesItsDischarge) {
  expect_fit_reproduces_the_discharge("b1_q150.toml", "bed.drag_coefficient");
}

TEST(ColumnFit, NoValueInTheAllowedRangeIsAnErrorNamingIt) {
  // 10 m^3/s through the 0.9 m flume at z_ws = 0.217 m: no drag coefficient C_d >= 0 carries it.
  try {
    gs::fit_column_parameter(gs::testing::case_path("b1_q90.toml"), {"flow.discharge=10"}, "bed.drag_coefficient");
    FAIL() << "a discharge no value carries was fitted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bed.drag_coefficient"), std::string::npos) << what;
    EXPECT_NE(what.find("value >= 0"), std::string::npos) << what;
  }
}

TEST(ColumnFit, AKeyThatIsNoClosureParameterIsAnError) {
  EXPECT_THROW(gs::fit_column_parameter(gs::testing::case_path("b1_q90.toml"), {}, "numerics.cfl"),
               std::invalid_argument);
  EXPECT_THROW(gs::fit_column_parameter(gs::testing::case_path("b1_q90.toml"), {}, "turbulence.model"),
               std::invalid_argument);
}

TEST(ColumnFit, TheCalibratedBedsGiveEachPaperDepthWithinFourMillimetres) {
  // Each of the paper's cases on its bed file's calibrated twin (cases/beds/b?_calibrated.toml): the column
  // model's normal depth for the case's q against the experiment's z_ws (docs/calibration.md's table).
  const auto dir = std::filesystem::temp_directory_path() / "gravelsph_calibrated_beds";
  std::filesystem::create_directories(dir);
  const std::pair<const char*, const char*> cases[] = {{"b1_q90", "b1"},  {"b1_q120", "b1"}, {"b1_q150", "b1"},
                                                       {"b1_q180", "b1"}, {"b2_q90", "b2"},  {"b2_q150", "b2"},
                                                       {"b2_q220", "b2"}, {"b2_q250", "b2"}};
  for (const auto& [name, bed] : cases) {
    const auto paper =
        gs::config::CaseFile::load(gs::testing::case_path(std::string(name) + ".toml"), gs::case_schema());
    const auto file = dir / (std::string(name) + ".toml");
    std::ofstream(file) << fmt::format(
        "include = \"{}/cases/beds/{}_calibrated.toml\"\n[case]\nname = \"{}\"\n[flow]\ndischarge = {}\n"
        "water_surface = {}\n",
        GRAVELSPH_SOURCE_DIR, bed, name, paper.real("flow.discharge"), paper.real("flow.water_surface"));
    const auto c = gs::config::CaseFile::load(file, gs::case_schema());
    EXPECT_NE(c.real("bed.grain_size"), paper.real("bed.grain_size")) << name;
    const gs::BedClosures closures = gs::bed_closures(c);
    const double z_ws = gs::solve_column_for_discharge(gs::column_input(c, closures), gs::case_unit_discharge(c)).z_ws;
    EXPECT_NEAR(z_ws, c.real("flow.water_surface"), 0.004) << name;
  }
  std::filesystem::remove_all(dir);
}
