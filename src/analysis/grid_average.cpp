#include "analysis/grid_average.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/kernel.hpp"

namespace gs {

GridAverages average_on_grid(const GridColumns& grid, const GridParticles& p, double h) {
  const std::size_t nodes = grid.x.size() * static_cast<std::size_t>(grid.nz);
  const std::size_t nf = p.fields.size();
  GridAverages a;
  a.fill.assign(nodes, 0.0);
  a.fields.assign(nf, std::vector<double>(nodes, 0.0));
  for (std::size_t b = 0; b < p.x.size(); ++b) {
    const CubicSpline k(h * p.scale[b]);
    const double reach = k.support();
    const int j_lo = std::max(0, static_cast<int>(std::ceil((p.z[b] - reach - grid.z0) / grid.dz)));
    const int j_hi = std::min(grid.nz - 1, static_cast<int>(std::floor((p.z[b] + reach - grid.z0) / grid.dz)));
    for (std::size_t c = 0; c < grid.x.size(); ++c) {
      const double dx = grid.x[c] - p.x[b];
      if (std::abs(dx) >= reach) continue;
      for (int j = j_lo; j <= j_hi; ++j) {
        const double dz = grid.z0 + j * grid.dz - p.z[b];
        const double w = p.volume[b] * k.W(std::sqrt(dx * dx + dz * dz));
        if (w == 0.0) continue;
        const std::size_t n = c * static_cast<std::size_t>(grid.nz) + static_cast<std::size_t>(j);
        a.fill[n] += w;
        for (std::size_t f = 0; f < nf; ++f) a.fields[f][n] += w * p.fields[f][b];
      }
    }
  }
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  a.sums = a.fields;
  for (std::size_t n = 0; n < nodes; ++n)
    for (std::size_t f = 0; f < nf; ++f) a.fields[f][n] = a.fill[n] >= 0.5 ? a.fields[f][n] / a.fill[n] : nan;
  return a;
}

double grid_surface(const GridColumns& grid, const GridAverages& a, int column) {
  const std::size_t base = static_cast<std::size_t>(column) * static_cast<std::size_t>(grid.nz);
  for (int j = grid.nz - 1; j > 0; --j) {
    const double above = a.fill[base + j], below = a.fill[base + j - 1];
    if (above < 0.5 && below >= 0.5) return grid.z0 + (j - 1) * grid.dz + grid.dz * (below - 0.5) / (below - above);
  }
  return a.fill[base + grid.nz - 1] >= 0.5 ? grid.z0 + (grid.nz - 1) * grid.dz
                                           : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace gs
