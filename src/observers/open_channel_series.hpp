#pragma once
// What an open-channel run records at every diagnostics time (open_channel.csv): the particles and
// mass let in by the porous inflow and out past the imaginary wall, the fluid mass held and its
// balance, the wall height H_ow, the water surface at X_l, X_m and X_r, and the discharge through X_m.
#include "geometry/open_channel.hpp"
#include "particles/particle_set.hpp"
#include "sim/runner.hpp"

namespace gs {

// The discharge per unit width through the section x, from the fluid particles in the slab
// |x_b - x| < width/2: q = sum_b (m_b / rho_b) u_b / width (m_b / rho_b is the fluid volume, so that
// this is the superficial flux phi u integrated over the depth).
double section_discharge(const ParticleSet& ps, double x, double width);

// The observer, from what the state's fixes let through (Fixes::flux) and the height of its
// hydrostatic-pressure open boundary. The balance is
//   fluid mass - (fluid mass at the start + mass in - mass out - mass back through the inlet),
// zero to round-off when nothing is lost or duplicated.
Observer open_channel_observer(const SimState& state, const OpenChannelGeometry& geometry, double z_b);

}  // namespace gs
