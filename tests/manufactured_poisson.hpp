#pragma once
// A manufactured solution of the projection's operator, div(beta grad p) = f, on a strip periodic in
// x (period 1) with a wall at z = 0 and a free surface z_s(x) = 0.6 + 0.1 sin(2 pi x):
//   p = z_s(x)^2 - z^2  (p = 0 on the surface, dp/dz = 0 at the wall),  beta = 0.6 + 0.3 z.
// The level set of the cells is the vertical distance to the surface, so the surface crosses grid
// lines between cell centres and the ghost-fluid treatment is exercised in x and z.
#include <cmath>
#include <numbers>

#include "mesh/projection.hpp"

namespace gs::testing {

struct ManufacturedPoisson {
  static double surface(double x) { return 0.6 + 0.1 * std::sin(2.0 * std::numbers::pi * x); }
  static double exact(double x, double z) { return surface(x) * surface(x) - z * z; }
  static double beta(double z) { return 0.6 + 0.3 * z; }
  static double source(double x, double z) {
    const double k = 2.0 * std::numbers::pi, zs = surface(x), d1 = 0.1 * k * std::cos(k * x),
                 d2 = -0.1 * k * k * std::sin(k * x);
    return beta(z) * (2.0 * (d1 * d1 + zs * d2) - 2.0) - 0.6 * z;
  }

  explicit ManufacturedPoisson(int n) : grid{0.0, -1.0 / n, 1.0 / n, n, n + 1, true}, projection(grid) {
    using mesh::Staggering;
    mesh::MeshFields f;
    f.fill.assign(grid.cells(), 0.0);
    f.wall_fill.assign(grid.cells(), 0.0);
    for (int k = 0; k < grid.nz; ++k)
      for (int i = 0; i < grid.nx; ++i) {
        const double xc = grid.node_x(Staggering::Centre, i), zc = grid.node_z(Staggering::Centre, k);
        const std::size_t c = grid.cell(i, k);
        if (zc < 0.0)
          f.wall_fill[c] = 1.0;
        else
          f.fill[c] = (surface(xc) - zc) / grid.dx + 0.5;  // psi = fill - 1/2
      }
    const std::size_t nfx = grid.nodes(Staggering::XFace), nfz = grid.nodes(Staggering::ZFace);
    f.ux.assign(nfx, 0.0);
    f.kx.assign(nfx, 0.0);
    f.uz.assign(nfz, 0.0);
    f.kz.assign(nfz, 0.0);
    f.phix.resize(nfx);
    f.phiz.resize(nfz);
    for (int k = 0; k < grid.nodes_z(Staggering::XFace); ++k)
      for (int i = 0; i < grid.nodes_x(Staggering::XFace); ++i)
        f.phix[grid.node(Staggering::XFace, i, k)] = beta(grid.node_z(Staggering::XFace, k));
    for (int k = 0; k < grid.nodes_z(Staggering::ZFace); ++k)
      for (int i = 0; i < grid.nodes_x(Staggering::ZFace); ++i)
        f.phiz[grid.node(Staggering::ZFace, i, k)] = beta(grid.node_z(Staggering::ZFace, k));
    system = projection.assemble(std::move(f), 1.0, {1.0, 0.0, 0.01});  // rho = 1, dt = 1: beta = phi
    for (int k = 0; k < grid.nz; ++k)
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t c = grid.cell(i, k);
        if (projection.types()[c] == mesh::CellType::Fluid)
          system.rhs[c] = -source(grid.node_x(Staggering::Centre, i), grid.node_z(Staggering::Centre, k));
      }
  }
  // Largest |p - exact| over the fluid cells.
  [[nodiscard]] double max_error(const std::vector<double>& p) const {
    double e = 0.0;
    for (int k = 0; k < grid.nz; ++k)
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t c = grid.cell(i, k);
        if (projection.types()[c] != mesh::CellType::Fluid) continue;
        const double xc = grid.node_x(mesh::Staggering::Centre, i), zc = grid.node_z(mesh::Staggering::Centre, k);
        e = std::max(e, std::abs(p[c] - exact(xc, zc)));
      }
    return e;
  }

  mesh::Grid grid;
  mesh::Projection projection;
  mesh::PoissonSystem system;
};

}  // namespace gs::testing
