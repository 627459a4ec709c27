#include "geometry/presets.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace gs {

ShapesSpec dam_break_shapes(const DamBreakSpec& s, double l0) {
  const int ncx = lattice_count(s.column_width, l0, "geometry.column_width");
  (void)lattice_count(s.column_height, l0, "geometry.column_height");
  if (ncx >= lattice_count(s.tank_length, l0, "geometry.tank_length"))
    throw std::invalid_argument("geometry.column_width must be smaller than geometry.tank_length");
  ShapesSpec out{s.tank_length, s.tank_height, {}, {}, {}};
  out.fluid.push_back({Polygon::rectangle({0.0, 0.0}, {s.column_width, s.column_height})});
  return out;
}

Layout dam_break_layout(const DamBreakSpec& s, const WallSpec& walls, const FluidProperties& fluid) {
  Layout out = shapes_layout(dam_break_shapes(s, walls.l0), walls, fluid);
  out.description = fmt::format("dam break: column {:.4g} m x {:.4g} m in a tank {:.4g} m long", s.column_width,
                                s.column_height, s.tank_length);
  return out;
}

ShapesSpec still_water_shapes(const StillWaterSpec& s, double l0) {
  (void)lattice_count(s.water_depth, l0, "geometry.water_depth");
  ShapesSpec out{s.tank_length, s.tank_height, {}, {}, {}};
  out.fluid.push_back({Polygon::rectangle({0.0, 0.0}, {s.tank_length, s.water_depth})});
  return out;
}

Layout still_water_layout(const StillWaterSpec& s, const WallSpec& walls, const FluidProperties& fluid) {
  Layout out = shapes_layout(still_water_shapes(s, walls.l0), walls, fluid);
  out.description = fmt::format("still water: depth {:.4g} m in a tank {:.4g} m long", s.water_depth, s.tank_length);
  return out;
}

}  // namespace gs
