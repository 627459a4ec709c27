#pragma once
// The built-in tank layouts as presets of the shapes (shapes_layout.hpp): the dam break and still water
// are a tank holding one fluid block, built by the same code as any case of geometry.type = "shapes"
// (and written out as one by `gravelsph check CASE --expand`).
#include "geometry/layouts.hpp"
#include "geometry/shapes_layout.hpp"

namespace gs {

// Dam break: a column column_width x column_height (as many lattice columns and rows) against the
// left wall of a tank tank_length long with walls tank_height high (open top).
struct DamBreakSpec {
  double column_width, column_height, tank_length, tank_height;
};
// std::invalid_argument when a length is not a whole number of spacings l0 or the column fills the tank.
ShapesSpec dam_break_shapes(const DamBreakSpec& spec, double l0);
Layout dam_break_layout(const DamBreakSpec& spec, const WallSpec& walls, const FluidProperties& fluid);

// Still water, water_depth / l0 rows deep, in a tank tank_length long with walls tank_height high.
struct StillWaterSpec {
  double tank_length, water_depth, tank_height;
};
ShapesSpec still_water_shapes(const StillWaterSpec& spec, double l0);
Layout still_water_layout(const StillWaterSpec& spec, const WallSpec& walls, const FluidProperties& fluid);

}  // namespace gs
