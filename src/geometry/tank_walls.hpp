#pragma once
// The walls of an open-topped tank, shared by the tank layouts.
#include "geometry/layouts.hpp"

namespace gs {

// Wall particles of an open-topped tank with wall surfaces x = 0, x = nx l0 and z = 0: layers k l0
// outside each surface, the bottom spanning the corners, the sides up to nz l0.
template <class Pressure>
void add_tank_walls(ParticleSet& ps, int nx, int nz, const WallSpec& walls, double rho0, Pressure&& pressure) {
  const double l0 = walls.l0, mass = rho0 * l0 * l0;
  auto add = [&](double x, double z) {
    ps.add(Kind::Wall, x, z, mass, rho0);
    ps.p.back() = pressure(x, z);
  };
  const int n = walls.layers;
  for (int k = 0; k < n; ++k)
    for (int i = 1 - n; i < nx + n; ++i) add(i * l0, -k * l0);
  for (int k = 0; k < n; ++k)
    for (int j = 1; j <= nz; ++j) {
      add(-k * l0, j * l0);
      add((nx + k) * l0, j * l0);
    }
}

}  // namespace gs
