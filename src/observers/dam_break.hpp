#pragma once
// Observables of the dam break compared with Martin & Moyce (1952).
#include "sim/state.hpp"

namespace gs {

struct DamBreakFront {
  double front;  // surge-front distance from the back wall: the rightmost fluid particle, m (a at t = 0)
  // Residual column height: the water level (observers/water_level.hpp) one kernel support (2h) from the
  // back wall, where the kernel is no longer truncated by the wall, m.
  double column_height;
};

DamBreakFront dam_break_front(const SimState& state);

}  // namespace gs
