#include "observers/water_level.hpp"

#include <algorithm>
#include <cmath>

#include "observers/point_average.hpp"

namespace gs {

double fluid_fraction(const SimState& s, double x, double z) {
  return point_sums(s, x, z, [](std::uint32_t) { return 0.0; }).volume;
}

double water_level(const SimState& s, double x, double z_floor) {
  const auto& ps = s.particles;
  double top = z_floor;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::Fluid) top = std::max(top, ps.z[i]);
  const double dz = 0.25 * s.discretisation.l0;
  double z = top + s.discretisation.support();
  double c_above = fluid_fraction(s, x, z);
  for (; z > z_floor; z -= dz) {
    const double c = fluid_fraction(s, x, z - dz);
    if (c >= 0.5) return z - dz + dz * (c - 0.5) / std::max(1e-300, c - c_above);
    c_above = c;
  }
  return z_floor;
}

}  // namespace gs
