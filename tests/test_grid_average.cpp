// The measuring-zone grid of the open-channel analysis (analysis/grid_average.hpp): kernel averages
// of particle fields at fixed nodes, the free surface and the discharge through a column.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/grid_average.hpp"

namespace {

constexpr double l0 = 0.005, h = 1.2 * l0;

// Particles on the l0 lattice filling [0, 0.3] x [0, depth], with u = 0.2 + 3 z.
struct Lattice {
  std::vector<double> x, z, volume, scale, u, flux;
};
Lattice lattice(double depth) {
  Lattice p;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; (j + 0.5) * l0 < depth; ++j) {
      p.x.push_back((i + 0.5) * l0);
      p.z.push_back((j + 0.5) * l0);
      p.volume.push_back(l0 * l0);
      p.scale.push_back(1.0);
      p.u.push_back(0.2 + 3.0 * p.z.back());
      p.flux.push_back(p.u.back());  // phi = 1
    }
  return p;
}

gs::GridColumns columns() {
  gs::GridColumns g;
  g.x = {0.1, 0.15, 0.2};
  g.z0 = 0.0025;
  g.dz = 0.005;
  g.nz = 40;
  return g;
}

TEST(GridAverage, ReproducesALinearFieldInsideTheWater) {
  const Lattice p = lattice(0.1);
  const gs::GridColumns g = columns();
  const gs::GridAverages a = gs::average_on_grid(g, {p.x, p.z, p.volume, p.scale, {p.u}}, h);
  for (int j = 4; j < 16; ++j) {  // away from the bottom and the surface
    const double z = g.z0 + j * g.dz;
    EXPECT_NEAR(a.fields[0][g.nz + j], 0.2 + 3.0 * z, 1e-9) << "z = " << z;
    EXPECT_NEAR(a.fill[g.nz + j], 1.0, 0.01) << "z = " << z;
  }
}

TEST(GridAverage, SurfaceLiesWhereTheFillIsOneHalf) {
  const Lattice p = lattice(0.1);  // rows up to 0.0975: the water ends at 0.1
  const gs::GridColumns g = columns();
  const gs::GridAverages a = gs::average_on_grid(g, {p.x, p.z, p.volume, p.scale, {p.u}}, h);
  EXPECT_NEAR(gs::grid_surface(g, a, 1), 0.1, 0.1 * l0);
  for (int j = 25; j < g.nz; ++j) EXPECT_TRUE(std::isnan(a.fields[0][g.nz + j])) << "dry node " << j;
}

TEST(GridAverage, ColumnIntegralOfTheSmoothedFluxIsTheDischarge) {
  const double depth = 0.1;
  const Lattice p = lattice(depth);
  gs::GridColumns g = columns();
  g.z0 -= 4 * g.dz;  // the column covers the kernel support below the lowest particles too
  g.nz += 4;
  const gs::GridAverages a = gs::average_on_grid(g, {p.x, p.z, p.volume, p.scale, {p.flux}}, h);
  double q = 0.0;
  for (int j = 0; j < g.nz; ++j) q += a.sums[0][g.nz + j] * g.dz;
  const double exact = 0.2 * depth + 1.5 * depth * depth;  // integral of 0.2 + 3 z from 0 to the depth
  EXPECT_NEAR(q, exact, 3e-3 * exact);                     // the quadrature of a field smoothed over h = 1.2 dz
}

}  // namespace
