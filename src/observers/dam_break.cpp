#include "observers/dam_break.hpp"

#include <algorithm>

#include "observers/water_level.hpp"

namespace gs {

DamBreakFront dam_break_front(const SimState& s) {
  const auto& ps = s.particles;
  double front = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::Fluid) front = std::max(front, ps.x[i]);
  return {front, water_level(s, s.discretisation.support(), 0.0)};
}

}  // namespace gs
