#include "mesh/grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace gs::mesh {

Grid cover(double x_min, double x_max, double z_min, double z_max, double spacing, bool periodic_x) {
  if (!(spacing > 0.0) || !(x_max > x_min) || !(z_max >= z_min))
    throw std::invalid_argument("mesh: a grid needs a positive spacing and a non-empty region");
  Grid g;
  g.periodic_x = periodic_x;
  if (periodic_x) {
    g.nx = std::max(1, static_cast<int>(std::lround((x_max - x_min) / spacing)));
    g.dx = (x_max - x_min) / g.nx;
    g.x0 = x_min;
  } else {
    g.dx = spacing;
    g.nx = std::max(1, static_cast<int>(std::ceil((x_max - x_min) / spacing - 1e-9)));
    g.x0 = x_min;
  }
  g.nz = std::max(1, static_cast<int>(std::ceil((z_max - z_min) / g.dx - 1e-9)));
  g.z0 = z_min;
  return g;
}

}  // namespace gs::mesh
