// The layout built from shapes (geometry.type = "shapes"): its regions read from arrays of tables,
// the errors named at the region, key and line, the particles it places and the porosity field of
// its zones.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "closures/porous_medium.hpp"
#include "geometry/polygon.hpp"
#include "geometry/shapes_layout.hpp"

namespace {

constexpr double l0 = 0.01, rho0 = 1000.0, g = 9.81;

std::string shapes_case(const std::string& regions) {
  return "[case]\nname = \"shapes\"\n"
         "[geometry]\ntype = \"shapes\"\ntank_length = 0.4\ntank_height = 0.3\n" +
         regions +
         "[numerics]\nparticle_spacing = 0.01\nend_time = 0.1\n"
         "[output]\nsnapshot_interval = 0.05\n";
}

const std::string water = "[[geometry.regions]]\nkind = \"fluid\"\nrectangle = [[0.0, 0.0], [0.2, 0.1]]\n";

std::vector<gs::config::Diagnostic> errors_of(const std::string& text) {
  try {
    const auto c = gs::config::CaseFile::parse(text, "shapes.toml", gs::case_schema());
    gs::set_up(c);
  } catch (const gs::config::CaseError& e) {
    return e.diagnostics;
  }
  return {};
}

gs::FluidProperties still_fluid() {
  gs::FluidProperties f;
  f.rho0 = rho0;
  f.gz = -g;
  return f;
}

}  // namespace

TEST(Polygon, ContainsItsInsideAndNotItsOutside) {
  const gs::Polygon tri({{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}});
  EXPECT_TRUE(tri.contains(0.2, 0.2));
  EXPECT_FALSE(tri.contains(0.6, 0.6));
  EXPECT_NEAR(tri.area(), 0.5, 1e-15);
}

TEST(Polygon, ABowTieCrossesItselfAndASquareDoesNot) {
  const gs::Polygon bow({{0.0, 0.0}, {1.0, 1.0}, {1.0, 0.0}, {0.0, 1.0}});
  ASSERT_TRUE(bow.crossing().has_value());
  EXPECT_EQ((*bow.crossing())[0], 1u);
  EXPECT_EQ((*bow.crossing())[1], 3u);
  EXPECT_FALSE(gs::Polygon::rectangle({0.0, 0.0}, {1.0, 1.0}).crossing().has_value());
}

TEST(Polygon, RectanglesSharingAnEdgeDoNotOverlapButSharingAreaDo) {
  const auto a = gs::Polygon::rectangle({0.0, 0.0}, {2.0, 1.0});
  EXPECT_FALSE(a.overlaps(gs::Polygon::rectangle({2.0, 0.0}, {3.0, 1.0})));
  EXPECT_TRUE(a.overlaps(gs::Polygon::rectangle({1.0, 0.0}, {3.0, 1.0})));   // edges along each other
  EXPECT_TRUE(a.overlaps(gs::Polygon::rectangle({0.5, 0.25}, {1.0, 0.5})));  // one inside the other
}

TEST(CaseFileTables, RegionsAreReadInOrderWithTheirDefaults) {
  const auto c = gs::config::CaseFile::parse(
      shapes_case(water +
                  "[[geometry.regions]]\nkind = \"porous\"\nrectangle = [[0.1, 0.0], [0.2, 0.3]]\nporosity = 0.4\n"
                  "grain_size = 0.01\n"),
      "shapes.toml", gs::case_schema());
  const auto& r = c.tables("geometry.regions");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].string("kind"), "fluid");
  EXPECT_EQ(r[0].real_array("velocity"), (std::vector<double>{0.0, 0.0}));
  EXPECT_FALSE(r[0].applies("porosity"));
  EXPECT_EQ(r[1].real("porosity"), 0.4);
  EXPECT_EQ(r[1].real("ergun_viscous"), 150.0);
}

TEST(CaseFileTables, APorosityOutOfRangeNamesTheRegionKeyAndLine) {
  const auto e =
      errors_of(shapes_case(
          water + "[[geometry.regions]]\nkind = \"porous\"\nrectangle = [[0.1, 0.0], [0.2, 0.3]]\nporosity = 1.2\n"
                  "grain_size = 0.01\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.regions[2].porosity");
  EXPECT_EQ(e[0].line, 13);
  EXPECT_NE(e[0].message.find("0 < value <= 1"), std::string::npos) << e[0].message;
}

TEST(CaseFileTables, AKeyOfAnotherKindIsNotUsed) {
  const auto e = errors_of(shapes_case(water + "[[geometry.regions]]\nkind = \"wall\"\n"
                                               "rectangle = [[0.3, 0.0], [0.35, 0.1]]\nporosity = 0.5\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.regions[2].porosity");
  EXPECT_NE(e[0].message.find("not used when kind = 'wall'"), std::string::npos) << e[0].message;
}

TEST(CaseFileTables, AnUnknownKeySuggestsTheField) {
  const auto e = errors_of(shapes_case(water + "[[geometry.regions]]\nkind = \"fluid\"\n"
                                               "rectangel = [[0.3, 0.0], [0.35, 0.1]]\n"));
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e[0].key, "geometry.regions[2].rectangel");
  EXPECT_NE(e[0].message.find("did you mean 'rectangle'"), std::string::npos) << e[0].message;
}

TEST(CaseFileTables, TheResolvedListingReadsBackToTheSameRegions) {
  const auto c = gs::config::CaseFile::parse(shapes_case(water), "shapes.toml", gs::case_schema());
  const auto again = gs::config::CaseFile::parse(c.resolved_toml(), "resolved.toml", gs::case_schema());
  ASSERT_EQ(again.tables("geometry.regions").size(), 1u);
  EXPECT_EQ(again.tables("geometry.regions")[0].points("rectangle"),
            c.tables("geometry.regions")[0].points("rectangle"));
}

TEST(ShapesCase, FluidOutsideTheTankNamesTheRegion) {
  const auto e =
      errors_of(shapes_case("[[geometry.regions]]\nkind = \"fluid\"\nrectangle = [[0.0, 0.0], [0.5, 0.1]]\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.regions[1].rectangle");
  EXPECT_EQ(e[0].line, 9);
  EXPECT_NE(e[0].message.find("outside the tank"), std::string::npos) << e[0].message;
}

TEST(ShapesCase, APolygonThatCrossesItselfNamesItsEdges) {
  const auto e = errors_of(shapes_case(
      water + "[[geometry.regions]]\nkind = \"wall\"\npolygon = [[0.3, 0.0], [0.35, 0.1], [0.35, 0.0], [0.3, 0.1]]\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.regions[2].polygon");
  EXPECT_NE(e[0].message.find("crosses itself: its edges 1 and 3"), std::string::npos) << e[0].message;
}

TEST(ShapesCase, OverlappingWallBodiesAreRefused) {
  const auto e = errors_of(
      shapes_case(water + "[[geometry.regions]]\nkind = \"wall\"\nrectangle = [[0.25, 0.0], [0.3, 0.1]]\n"
                          "[[geometry.regions]]\nkind = \"wall\"\nrectangle = [[0.28, 0.05], [0.35, 0.2]]\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.regions[3].rectangle");
  EXPECT_NE(e[0].message.find("overlaps the wall body geometry.regions[2]"), std::string::npos) << e[0].message;
}

TEST(ShapesCase, ARegionNeedsExactlyOneOutline) {
  const auto e = errors_of(shapes_case("[[geometry.regions]]\nkind = \"fluid\"\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "geometry.regions[1].rectangle");
}

// A block on the lattice holds its area's mass, its top row on its top edge, with the pressure of a
// free surface half a spacing above.
TEST(ShapesLayout, ABlockOnTheLatticeHoldsItsAreasMassUnderItsOwnSurface) {
  gs::ShapesSpec s{0.4, 0.3, {{gs::Polygon::rectangle({0.0, 0.0}, {0.2, 0.1}), {0.5, 0.0}}}, {}, {}};
  const auto layout = gs::shapes_layout(s, {l0, 3}, still_fluid());
  const auto& ps = layout.particles;
  double mass = 0.0, top = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    mass += ps.m[i];
    top = std::max(top, ps.z[i]);
    EXPECT_NEAR(ps.p[i], rho0 * g * (0.1 + 0.5 * l0 - ps.z[i]), 1e-9);
    EXPECT_EQ(ps.u[i], 0.5);
  }
  EXPECT_NEAR(mass, rho0 * 0.2 * 0.1, 1e-9);
  EXPECT_NEAR(top, 0.1, 1e-12);
}

// Inside a porous zone the water sits on the zone's lattice, each particle of the reference density
// (mass rho0 phi times its cell), so that the zone holds phi times its area of water, and the clear
// water beside it the rest of the block.
TEST(ShapesLayout, APorousZoneHoldsPorosityTimesItsAreaOfWater) {
  const double phi = 0.5;
  gs::ShapesSpec s{0.4,
                   0.3,
                   {{gs::Polygon::rectangle({0.0, 0.0}, {0.4, 0.2}), {0.0, 0.0}}},
                   {},
                   {{gs::Polygon::rectangle({0.14, 0.0}, {0.26, 0.2}), phi}}};
  const auto layout = gs::shapes_layout(s, {l0, 3}, still_fluid());
  const auto& ps = layout.particles;
  double zone_mass = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid || ps.phi[i] == 1.0) continue;
    EXPECT_EQ(ps.phi[i], phi);
    EXPECT_GT(ps.x[i], 0.145);  // the zone's field: its outline moved by (l0/2, l0/2)
    EXPECT_LT(ps.x[i], 0.265);
    zone_mass += ps.m[i];
  }
  EXPECT_NEAR(zone_mass, rho0 * phi * 0.12 * 0.2, 1e-9);
  double total = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == gs::Kind::Fluid) total += ps.m[i];
  // The block spans the tank, whose right wall takes the last lattice column: 0.39 m of water.
  EXPECT_NEAR(total, rho0 * (0.39 * 0.2 - (1.0 - phi) * 0.12 * 0.2), 1e-9);
}

TEST(ShapesLayout, AWallBodyIsAsThickAsTheTanksWalls) {
  gs::ShapesSpec s{0.4,
                   0.3,
                   {{gs::Polygon::rectangle({0.0, 0.0}, {0.1, 0.1}), {0.0, 0.0}}},
                   {gs::Polygon::rectangle({0.2, 0.0}, {0.3, 0.1})},
                   {}};
  const auto layout = gs::shapes_layout(s, {l0, 3}, still_fluid());
  const auto& ps = layout.particles;
  int inside = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == gs::Kind::Wall && ps.x[i] > 0.195 && ps.x[i] < 0.305 && ps.z[i] > 0.005) {
      ++inside;
      const double depth = std::min({ps.x[i] - 0.2, 0.3 - ps.x[i], ps.z[i], 0.1 - ps.z[i]});
      EXPECT_LE(depth, 2 * l0 + 1e-9);
    }
  }
  // 11 x 10 lattice points above the floor, less the 5 x 5 core more than two spacings inside.
  EXPECT_EQ(inside, 11 * 10 - 5 * 5);
}

TEST(PorousZones, PorosityAndDragFollowTheZones) {
  gs::DragLaw drag;
  drag.c1 = 50.0;
  drag.c2 = 2.0;
  drag.d_s = 0.0159;
  const auto medium = gs::PorousMedium::zones({{gs::Polygon::rectangle({0.3, 0.0}, {0.59, 0.4}), 0.49, drag}});
  EXPECT_EQ(medium.porosity(0.4, 0.1), 0.49);
  EXPECT_EQ(medium.porosity(0.2, 0.1), 1.0);
  const auto k = medium.drag(0.4, 0.1, 0.49);
  EXPECT_NEAR(k.kv, 50.0 * 0.51 * 0.51 / (0.49 * 0.49) * 1e-6 / (0.0159 * 0.0159), 1e-12);
  EXPECT_NEAR(k.kd, 2.0 * 0.51 / (0.49 * 0.0159), 1e-12);
  EXPECT_EQ(medium.drag(0.7, 0.1, 1.0).kd, 0.0);
  EXPECT_FALSE(medium.vertical_skeleton_force());
}

// The zone's rows fit each of its columns, so that a flooded zone's free surface is level with the
// clear water's: every particle of the tank starts hydrostatic below the same level.
TEST(ShapesLayout, AFloodedZoneStartsHydrostaticBelowTheClearWatersLevel) {
  gs::ShapesSpec s{0.4,
                   0.3,
                   {{gs::Polygon::rectangle({0.0, 0.0}, {0.4, 0.2}), {0.0, 0.0}}},
                   {},
                   {{gs::Polygon::rectangle({0.14, 0.0}, {0.26, 0.3}), 0.49}}};
  const auto layout = gs::shapes_layout(s, {l0, 3}, still_fluid());
  const auto& ps = layout.particles;
  int zone = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != gs::Kind::Fluid) continue;
    zone += ps.phi[i] < 1.0;
    EXPECT_NEAR(ps.p[i], rho0 * g * (0.2 + 0.5 * l0 - ps.z[i]), 1e-6) << "at (" << ps.x[i] << ", " << ps.z[i] << ")";
  }
  EXPECT_GT(zone, 0);
}
