#pragma once
// The layout of geometry.type = "shapes" from the regions of a case: its fluid blocks, wall bodies and
// porous zones, each checked and, when wrong, reported at its region, key and line.
#include <optional>

#include "closures/porous_medium.hpp"
#include "config/case_file.hpp"
#include "config/schema.hpp"
#include "geometry/shapes_layout.hpp"

namespace gs {

// The fields of a table of geometry.regions.
std::vector<config::ParamSpec> region_fields();

struct ShapesCase {
  ShapesSpec spec;
  std::optional<PorousMedium> medium;  // the porous zones, when there are any
};

// Throws config::CaseError listing every region that is wrong: no outline or two, a rectangle without
// area, a polygon of fewer than three vertices or whose edges cross, a region outside the tank, wall
// bodies that overlap, or no fluid at all.
ShapesCase shapes_case(const config::CaseFile& c);

// The smallest porosity of the zones (1 without any).
double smallest_zone_porosity(const config::CaseFile& c);

}  // namespace gs
