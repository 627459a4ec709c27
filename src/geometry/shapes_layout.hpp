#pragma once
// A layout built from shapes: an open-topped tank (its walls as the tank layouts build them) holding
// fluid blocks, wall bodies and porous zones, each a polygon (a rectangle is one).
//
// Clear-water fluid fills the tank's lattice of spacing l0 (points (i l0, k l0), the walls' surfaces
// at x = 0, x = tank_length and z = 0): a point is filled when the centre of the cell below and to
// the left of it, (x - l0/2, z - l0/2), lies inside a block's outline, so that a block whose edges
// lie on the lattice holds its area's mass and, like the dam-break column, has its top row on its top
// edge and its free surface l0/2 higher. The water of a block thus stands half a spacing up and
// right of its outline, and a porous zone does the same (zone_field_outline): its porosity field and
// its own lattice cover its outline moved by (l0/2, l0/2), so that the cells of the clear water and of
// the zone tile the tank without a gap or an overlap at the zone's faces. The zone's lattice has
// columns about l0 / sqrt(phi) wide (rounded so that whole columns fit its bounding box), each with rows
// about as far apart, spaced to fit between the lowest and the highest water in it (as the standing
// wave's columns are), so that the zone's water reaches the clear water's level; one particle at the
// centre of each cell, of mass rho0 phi times its cell (the porous box's rule: every particle starts
// at the reference density).
// Wall bodies are dynamic boundary particles on the lattice points inside their outline within
// (wall_layers - 1) l0 of its edge, as thick as the tank's walls; no fluid is placed on a wall
// particle or inside a body.
// Each fluid particle starts with its block's velocity and the hydrostatic pressure below the free
// surface of its column (its block's top particle there plus half a spacing); a wall particle takes
// the hydrostatic pressure of the fluid column above or beside it.
#include <array>
#include <vector>

#include "geometry/layouts.hpp"
#include "geometry/polygon.hpp"

namespace gs {

struct ShapesSpec {
  double tank_length, tank_height;
  struct FluidBlock {
    Polygon outline;
    std::array<double, 2> velocity{0.0, 0.0};  // (u, w), m/s
  };
  struct PorousZone {
    Polygon outline;
    double porosity;
  };
  std::vector<FluidBlock> fluid;
  std::vector<Polygon> walls;
  std::vector<PorousZone> porous;  // the first zone holding a point gives it its lattice
};

Layout shapes_layout(const ShapesSpec& spec, const WallSpec& walls, const FluidProperties& fluid);

// Where a porous zone's porosity applies at particle spacing l0: its outline moved by (l0/2, l0/2).
inline Polygon zone_field_outline(const Polygon& outline, double l0) { return outline.moved(0.5 * l0, 0.5 * l0); }

}  // namespace gs
