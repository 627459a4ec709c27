#pragma once
// The wall particles under a hydrostatic-pressure open boundary (Section 4.2). Fluid leaves at the line
// X_out, so a wall particle whose support reaches past the line sees the fluid come towards it and never
// move away: by Eq. (1) alone its density would only grow. Under F_o = 1 the support that counts is the
// widest its pairs can have, with the fluid of the largest smoothing scale (the porous bed's),
// 2h (s_w + s_max) / 2; under Eq. (8)'s linear F_o it is the wall particle's own, 2h s_w, since there the
// fluid at the line feels no imaginary wall and the wall particles beside it are what holds it up
// (docs/model-choices.md, "Wall particles under the outlet"). Such a wall particle takes instead the
// pressure of the fluid around it, carried down to its own depth (after the wall pressure of Adami, Hu &
// Adams 2012, without their acceleration term):
//   P_w = sum_f W_wf (P_f + rho0 |g| (z_f - z_w)) / sum_f W_wf,
// with the density of Eq. (3) for that pressure and no continuity rate; wcsph.clamp_wall_density applies
// to it as to every wall when the scheme integrates. Without fluid in its support it keeps its pressure.
#include <vector>

#include "boundaries/open_boundary.hpp"
#include "sim/state.hpp"
#include "wcsph/equation_of_state.hpp"

namespace gs::wcsph {

// Sets the pressure and density of the wall particles within reach of the boundary's line, and zeroes
// their density rate in drho.
void set_outlet_wall_pressure(SimState& state, const OpenBoundary& boundary, const EquationOfState& eos,
                              double* drho);

}  // namespace gs::wcsph
