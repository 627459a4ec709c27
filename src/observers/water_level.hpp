#pragma once
// Water surface elevation at a streamwise position, from the kernel-interpolated fluid fraction
//   c(x, z) = sum_b V_b W(x - x_b, z - z_b),  V_b = m_b / (rho_b phi_b)   (fluid particles),
// which is ~1 inside the fluid and falls to 0 across the surface: the surface is the highest z
// where c = 1/2, found by stepping down from above the fluid in steps of l0/4 and refining
// linearly. Robust against single splashing particles, which never reach c = 1/2 alone.
#include "sim/state.hpp"

namespace gs {

// Returns the surface elevation at x, or z_floor if there is no fluid above z_floor.
double water_level(const SimState& state, double x, double z_floor);

// The fluid fraction c(x, z) described above.
double fluid_fraction(const SimState& state, double x, double z);

}  // namespace gs
