#include "case/shapes_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gs {

using config::field;
using config::Range;
using config::Type;

std::vector<config::ParamSpec> region_fields() {
  const std::vector<std::string> fluid{"fluid"}, porous{"porous"};
  std::vector<config::ParamSpec> f;
  f.push_back(field("kind", Type::String, std::nullopt, "",
                    "fluid: water filling the outline; wall: a solid body of wall particles; porous: a zone of "
                    "uniform porosity whose skeleton drags on the water in it (Eq. 6)",
                    {}, {"fluid", "wall", "porous"}));
  f.push_back(field("rectangle", Type::Points, std::vector<config::Point>{}, "m",
                    "the outline as two opposite corners [[x0, z0], [x1, z1]] (give this or polygon)"));
  f.push_back(field("polygon", Type::Points, std::vector<config::Point>{}, "m",
                    "the outline as its vertices in order, [[x, z], ...], at least three, edges not crossing (give "
                    "this or rectangle)"));
  f.push_back(field("velocity", Type::RealArray, std::vector<double>{0.0, 0.0}, "m/s",
                    "initial velocity [u, w] of the block's particles")
                  .when("kind", fluid));
  f.push_back(field("porosity", Type::Real, std::nullopt, "-", "porosity phi of the zone", Range{}.above(0).at_most(1))
                  .when("kind", porous));
  f.push_back(
      field("grain_size", Type::Real, std::nullopt, "m", "mean grain size d_s (d50) of the zone", Range{}.above(0))
          .when("kind", porous));
  f.push_back(field("ergun_viscous", Type::Real, 150.0, "-", "the zone's viscous drag coefficient c1 (Eq. 6)",
                    Range{}.at_least(0))
                  .when("kind", porous));
  f.push_back(
      field("ergun_form", Type::Real, 1.75, "-", "the zone's form-drag coefficient c2 (Eq. 6)", Range{}.at_least(0))
          .when("kind", porous));
  return f;
}

namespace {

constexpr const char* regions = "geometry.regions";

// The region's outline, or nullopt with its errors added.
std::optional<Polygon> outline(const config::Table& t, std::vector<config::Diagnostic>& errors) {
  const auto& rect = t.points("rectangle");
  const auto& poly = t.points("polygon");
  if (rect.empty() == poly.empty()) {
    errors.push_back(t.locate(rect.empty() ? "rectangle" : "polygon",
                              "give the outline once: either rectangle (two corners) or polygon (its vertices)"));
    return std::nullopt;
  }
  if (!rect.empty()) {
    if (rect.size() != 2 || rect[0][0] == rect[1][0] || rect[0][1] == rect[1][1]) {
      errors.push_back(t.locate("rectangle",
                                "needs two opposite corners [[x0, z0], [x1, z1]] with x0 != x1 and "
                                "z0 != z1"));
      return std::nullopt;
    }
    return Polygon::rectangle(rect[0], rect[1]);
  }
  if (poly.size() < 3) {
    errors.push_back(t.locate("polygon", fmt::format("has {} vertices; a polygon needs at least 3", poly.size())));
    return std::nullopt;
  }
  Polygon p(std::vector<Vertex>(poly.begin(), poly.end()));
  if (const auto edges = p.crossing()) {
    errors.push_back(t.locate("polygon", fmt::format("crosses itself: its edges {} and {} (edge k runs from vertex k "
                                                     "to the next) cross",
                                                     (*edges)[0], (*edges)[1])));
    return std::nullopt;
  }
  if (!(p.area() > 0.0)) {
    errors.push_back(t.locate("polygon", "encloses no area"));
    return std::nullopt;
  }
  return p;
}

}  // namespace

double smallest_zone_porosity(const config::CaseFile& c) {
  double phi = 1.0;
  for (const config::Table& t : c.tables(regions))
    if (t.string("kind") == "porous") phi = std::min(phi, t.real("porosity"));
  return phi;
}

ShapesCase shapes_case(const config::CaseFile& c) {
  std::vector<config::Diagnostic> errors;
  ShapesCase out;
  out.spec.tank_length = c.real("geometry.tank_length");
  out.spec.tank_height = c.real("geometry.tank_height");
  const double L = out.spec.tank_length, H = out.spec.tank_height, tol = 1e-9 * std::max(L, H);
  std::vector<PorousMedium::Zone> zones;
  std::vector<const config::Table*> wall_tables;
  for (const config::Table& t : c.tables(regions)) {
    const auto shape = outline(t, errors);
    if (!shape) continue;
    const char* key = t.points("rectangle").empty() ? "polygon" : "rectangle";
    const Vertex lo = shape->lower(), hi = shape->upper();
    if (lo[0] < -tol || lo[1] < -tol || hi[0] > L + tol || hi[1] > H + tol) {
      errors.push_back(t.locate(key, fmt::format("reaches outside the tank [0, {:.6g}] x [0, {:.6g}] m (its extent: "
                                                 "[{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m)",
                                                 L, H, lo[0], hi[0], lo[1], hi[1])));
      continue;
    }
    const std::string& kind = t.string("kind");
    if (kind == "fluid") {
      const auto& v = t.real_array("velocity");
      if (v.size() != 2) {
        errors.push_back(t.locate("velocity", "must have two components [u, w]"));
        continue;
      }
      out.spec.fluid.push_back({*shape, {v[0], v[1]}});
    } else if (kind == "wall") {
      for (std::size_t k = 0; k < out.spec.walls.size(); ++k)
        if (shape->overlaps(out.spec.walls[k]))
          errors.push_back(t.locate(key, fmt::format("overlaps the wall body {}: wall bodies may touch but not overlap",
                                                     wall_tables[k]->name)));
      out.spec.walls.push_back(*shape);
      wall_tables.push_back(&t);
    } else {
      DragLaw drag;
      drag.c1 = t.real("ergun_viscous");
      drag.c2 = t.real("ergun_form");
      drag.d_s = t.real("grain_size");
      drag.nu0 = c.real("fluid.kinematic_viscosity");
      out.spec.porous.push_back({*shape, t.real("porosity")});
      zones.push_back({zone_field_outline(*shape, c.real("numerics.particle_spacing")), t.real("porosity"), drag});
    }
  }
  if (errors.empty() && out.spec.fluid.empty())
    errors.push_back(c.locate(regions, "holds no fluid region (kind = \"fluid\"): the layout would have no water"));
  if (!errors.empty()) throw config::CaseError(std::move(errors));
  if (!zones.empty()) out.medium = PorousMedium::zones(std::move(zones));
  return out;
}

}  // namespace gs
