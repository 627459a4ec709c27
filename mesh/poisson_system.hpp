#pragma once
// A symmetric positive-definite 5-point system on the cells of a grid, as both linear solvers take it:
//   diag_c p_c - east_c p_E - east_W p_W - north_c p_N - north_S p_S = rhs_c,
// where E, W, N, S are the neighbours of cell c and east_c (north_c) couples c with its east (north)
// neighbour. A coupling across the grid's edge is zero unless the grid is periodic there.
#include <vector>

#include "mesh/grid.hpp"

namespace gs::mesh {

struct PoissonSystem {
  Grid grid;
  std::vector<double> diag, east, north, rhs;
  // 1 for the unknowns that are solved for; 0 for the rows that stand alone (no coupling:
  // diag p = rhs), such as the air and solid cells of the projection. A solver may drop those.
  std::vector<unsigned char> active;

  void reset(const Grid& g) {
    grid = g;
    const std::size_t n = g.cells();
    diag.assign(n, 0.0);
    east.assign(n, 0.0);
    north.assign(n, 0.0);
    rhs.assign(n, 0.0);
    active.assign(n, 0);
  }
  // A p at cell c (for residuals and tests).
  [[nodiscard]] double apply(const std::vector<double>& p, int i, int k) const {
    const std::size_t c = grid.cell(i, k);
    double s = diag[c] * p[c];
    if (const int e = grid.column(i + 1); e >= 0) s -= east[c] * p[grid.cell(e, k)];
    if (const int w = grid.column(i - 1); w >= 0) s -= east[grid.cell(w, k)] * p[grid.cell(w, k)];
    if (const int n = grid.row(k + 1); n >= 0) s -= north[c] * p[grid.cell(i, n)];
    if (const int b = grid.row(k - 1); b >= 0) s -= north[grid.cell(i, b)] * p[grid.cell(i, b)];
    return s;
  }
};

}  // namespace gs::mesh
