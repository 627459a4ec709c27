#include "case/expand.hpp"

#include <fmt/format.h>

#include "case/setup.hpp"
#include "config/schema.hpp"

namespace gs {

namespace {

// Why a built-in layout has no shapes form: the shapes build an open-topped tank on the tank's lattice.
std::string no_shapes_form(const std::string& type) {
  if (type == "open_channel")
    return "the shapes hold no open boundaries (the porous inflow and the imaginary-wall outlet) nor the bed's "
           "porosity profile";
  if (type == "standing_wave")
    return "its columns are spaced to fit a cosine surface, which a fluid block filling the lattice does not "
           "reproduce";
  return "the shapes build an open-topped tank, not a periodic domain";
}

std::string outline_toml(const Polygon& p) {
  const Vertex lo = p.lower(), hi = p.upper();
  const bool rectangle = p.vertices().size() == 4 && p.area() == (hi[0] - lo[0]) * (hi[1] - lo[1]);
  std::vector<config::Point> points;
  if (rectangle)
    points = {{lo[0], lo[1]}, {hi[0], hi[1]}};
  else
    for (const Vertex& v : p.vertices()) points.push_back({v[0], v[1]});
  return fmt::format("{} = {}", rectangle ? "rectangle" : "polygon", config::toml_literal(config::Value(points)));
}

std::string geometry_toml(const ShapesSpec& s, std::int64_t wall_layers) {
  std::string regions;
  for (const auto& b : s.fluid)
    regions += fmt::format("  {{ kind = \"fluid\", {}, velocity = {} }},\n", outline_toml(b.outline),
                           config::toml_literal(config::Value(std::vector<double>{b.velocity[0], b.velocity[1]})));
  for (const Polygon& w : s.walls) regions += fmt::format("  {{ kind = \"wall\", {} }},\n", outline_toml(w));
  return fmt::format("[geometry]\ntype = \"shapes\"\ntank_length = {}\ntank_height = {}\nwall_layers = {}\nregions = [\n{}]\n",
                     config::toml_literal(config::Value(s.tank_length)),
                     config::toml_literal(config::Value(s.tank_height)), wall_layers, regions);
}

}  // namespace

std::string expanded_case(const config::CaseFile& c) {
  const std::string& type = c.string("geometry.type");
  std::string text = c.resolved_toml();
  if (type == "shapes") return text;
  const double l0 = c.real("numerics.particle_spacing");
  ShapesSpec spec;
  if (type == "dam_break")
    spec = dam_break_shapes(dam_break_spec(c), l0);
  else if (type == "still_water")
    spec = still_water_shapes(still_water_spec(c), l0);
  else
    throw config::CaseError({c.locate("geometry.type", fmt::format("\"{}\" has no shapes form to expand into: {}",
                                                                   type, no_shapes_form(type)))});
  const std::string::size_type start = text.find("\n[geometry]\n");
  const std::string::size_type end = text.find("\n[", start + 1);
  text.replace(start + 1, end == std::string::npos ? std::string::npos : end - start - 1,
               geometry_toml(spec, c.integer("geometry.wall_layers")));
  return fmt::format("# geometry.type = \"{}\" written as the shapes it is built from (gravelsph check --expand)\n{}",
                     type, text);
}

}  // namespace gs
