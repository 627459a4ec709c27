#pragma once
// How WCSPH imposes a hydrostatic-pressure open boundary (Section 4.2): its imaginary particles act
// only on the pressure gradient of the fluid particles a within 2 h_a of the line X_out, Eq. (8):
//   Xi_a = - sum_o (1/rho_a) F_o dV_o grad_a W_ao (P_a + P_o),   F_o = (X_out - x_a) / (2 h_a),
// so that the wall's weight fades to nothing as a particle reaches the line (F_o = 1 with
// RelaxingFactor::None). A pair's smoothing length is the mean of the two, as in the pair loop, the
// imaginary particles' being h (porosity 1).
#include "boundaries/open_boundary.hpp"
#include "sim/state.hpp"

namespace gs::wcsph {

// Adds Xi_a of the boundary's lattice to the accelerations (ax, az) of every fluid particle.
void add_imaginary_wall_force(const SimState& state, const OpenBoundary& boundary, double* ax, double* az);

}  // namespace gs::wcsph
