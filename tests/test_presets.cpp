// The built-in tank layouts are presets of the shapes (geometry/presets.hpp): a dam break or still water
// case written out by `check --expand` (case/expand.hpp) is a shapes case that builds the same
// particles, and a layout without a shapes form is refused at its geometry.type, saying why.
#include <gtest/gtest.h>

#include <string>

#include "case/expand.hpp"
#include "case_runner.hpp"

namespace {

gs::config::CaseFile load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return gs::config::CaseFile::load(gs::testing::case_path(name), gs::case_schema(), overrides);
}

// The expanded text as a case of its own, and the two set-ups' particles compared value by value.
void expect_expansion_builds_the_same_particles(const std::string& name, const std::vector<std::string>& overrides) {
  const auto original = load(name, overrides);
  const std::string text = gs::expanded_case(original);
  const auto expanded = gs::config::CaseFile::parse(text, name + " expanded", gs::case_schema());
  EXPECT_EQ(expanded.string("geometry.type"), "shapes");
  const auto a = gs::set_up(original), b = gs::set_up(expanded);
  const auto &pa = a.state->particles, &pb = b.state->particles;
  ASSERT_EQ(pa.size(), pb.size());
  ASSERT_GT(pa.count(gs::Kind::Fluid), 0u);
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.kind[i], pb.kind[i]) << i;
    EXPECT_EQ(pa.x[i], pb.x[i]) << i;
    EXPECT_EQ(pa.z[i], pb.z[i]) << i;
    EXPECT_EQ(pa.m[i], pb.m[i]) << i;
    EXPECT_EQ(pa.p[i], pb.p[i]) << i;
    EXPECT_EQ(pa.rho[i], pb.rho[i]) << i;
  }
  EXPECT_EQ(a.scheme->summary(), b.scheme->summary());  // the same c0 and time step limits
}

TEST(Presets, AnExpandedDamBreakBuildsTheSameParticles) {
  expect_expansion_builds_the_same_particles("dam_break.toml", {"numerics.particle_spacing=0.005715"});
}

TEST(Presets, AnExpandedStillWaterTankBuildsTheSameParticles) {
  expect_expansion_builds_the_same_particles("still_water.toml", {"numerics.particle_spacing=0.02"});
}

// The dam break's column fills the lattice points (i l0, j l0), 1 <= i <= a/l0 and 1 <= j <= 2a/l0,
// each of mass rho0 l0^2 at the hydrostatic pressure below the surface half a spacing above its top row.
TEST(Presets, TheDamBreakColumnFillsItsLatticeUnderItsSurface) {
  const double l0 = 0.005715;
  const auto s = gs::set_up(load("dam_break.toml", {"numerics.particle_spacing=0.005715"}));
  const auto& ps = s.state->particles;
  const double a = 0.05715, H = 2 * a + 0.5 * l0, g = 9.81, rho0 = 1000.0;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    ++fluid;
    EXPECT_GT(ps.x[i], 0.5 * l0);
    EXPECT_LT(ps.x[i], a + 0.5 * l0);
    EXPECT_DOUBLE_EQ(ps.m[i], rho0 * l0 * l0);
    EXPECT_NEAR(ps.p[i], rho0 * g * (H - ps.z[i]), 1e-9 * rho0 * g * H);
  }
  EXPECT_EQ(fluid, 10u * 20u);
}

TEST(Presets, ALayoutWithoutAShapesFormIsRefusedAtItsType) {
  try {
    (void)gs::expanded_case(load("poiseuille.toml"));
    FAIL() << "a periodic channel has no shapes form";
  } catch (const gs::config::CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("geometry.type"), std::string::npos) << what;
    EXPECT_NE(what.find("periodic"), std::string::npos) << what;
  }
}

TEST(Presets, AShapesCaseExpandsToItself) {
  const auto c = load("porous_block_still_water.toml");
  EXPECT_EQ(gs::expanded_case(c), c.resolved_toml());
}

}  // namespace
