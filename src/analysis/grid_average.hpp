#pragma once
// Particle quantities averaged onto fixed grid nodes with the cubic spline (paper Section 5.1: a 5 mm
// grid over the measuring zone), each particle with its own smoothing length h_b (h / sqrt(phi_b) when
// the smoothing length scales in porous media):
//   fill(node) = sum_b V_b W(node - r_b, h_b),          V_b = m_b / (rho_b phi_b),
//   f(node)    = sum_b V_b f_b W(node - r_b, h_b) / fill(node),
// over fluid particles. fill is ~1 in the water and falls to 0 across the free surface; nodes with
// fill < 1/2 are dry and get NaN. The sums sum_b V_b f_b W are kept too: for f = phi u they are the
// kernel-smoothed flux m_b u_b / rho_b per unit area, whose integral over a column is the discharge
// whatever the particles' volumes add up to.
#include <span>
#include <vector>

namespace gs {

struct GridColumns {
  std::vector<double> x;  // the columns' positions, m
  double z0 = 0.0, dz = 0.0;
  int nz = 0;  // nodes z0 + j dz, j = 0..nz-1
};

struct GridParticles {
  std::span<const double> x, z, volume, scale;  // scale: h_b / h
  std::vector<std::span<const double>> fields;
};

struct GridAverages {
  std::vector<double> fill;                 // [column][node], column-major: c * nz + j
  std::vector<std::vector<double>> fields;  // one array per field, like fill
  std::vector<std::vector<double>> sums;    // sum_b V_b f_b W, likewise
};

// Averages over the particles for kernel smoothing length h.
GridAverages average_on_grid(const GridColumns& grid, const GridParticles& particles, double h);

// The free surface in one column: the highest z where fill crosses 1/2 coming down from above,
// linear between nodes; NaN if the column is dry.
double grid_surface(const GridColumns& grid, const GridAverages& a, int column);

}  // namespace gs
