#pragma once
// The porous medium's part of every step: each fluid particle takes the porosity of where it is and
// its drag rate K = K_v + K_d |u| of Eq. (6), which the schemes apply semi-implicitly.
#include <vector>

#include "closures/porous_medium.hpp"
#include "particles/particle_set.hpp"

namespace gs {

// phi of every fluid particle from its position, and K into drag (0 for the other particles).
void update_porosity_and_drag(ParticleSet& ps, const PorousMedium& medium, std::vector<double>& drag);

}  // namespace gs
