#pragma once
// Particle shifting as a fix style: the [shifting] section and the fix a case asks for.
#include "sim/styles.hpp"

namespace gs {

FixStyle particle_shifting_style();

}  // namespace gs
