#pragma once
// The Eulerian background mesh of the incompressible scheme: square cells of side dx over the
// domain, pressure at cell centres and the normal velocity (superficial flux) at cell faces, as on
// a marker-and-cell (MAC) grid. Periodic in x, and in z, when the particle domain is.
#include <cmath>
#include <cstddef>

namespace gs::mesh {

// Where a field's nodes sit: cell centres, x-faces (the west face of each cell) or z-faces (south).
enum class Staggering { Centre, XFace, ZFace };

struct Grid {
  double x0 = 0.0, z0 = 0.0;  // lower-left corner of cell (0, 0), m
  double dx = 0.0;            // cell side, m
  int nx = 0, nz = 0;         // cells along x and z
  bool periodic_x = false;
  bool periodic_z = false;  // only with periodic_x (the Taylor-Green vortex)

  [[nodiscard]] std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz); }
  [[nodiscard]] std::size_t cell(int i, int k) const {
    return static_cast<std::size_t>(k) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
  // Column index i brought into [0, nx) when periodic; -1 outside otherwise.
  [[nodiscard]] int column(int i) const {
    if (periodic_x) return ((i % nx) + nx) % nx;
    return i >= 0 && i < nx ? i : -1;
  }
  // Row index k brought into [0, nz) when periodic in z; -1 outside otherwise.
  [[nodiscard]] int row(int k) const {
    if (periodic_z) return ((k % nz) + nz) % nz;
    return k >= 0 && k < nz ? k : -1;
  }
  // The face indices of cell (i, k)'s east x-face and north z-face (its west and south faces are i and k).
  [[nodiscard]] int east_face(int i) const { return periodic_x ? column(i + 1) : i + 1; }
  [[nodiscard]] int north_face(int k) const { return periodic_z ? row(k + 1) : k + 1; }
  // Nodes of a staggering along x and z: faces add one at the far end unless periodic.
  [[nodiscard]] int nodes_x(Staggering s) const { return s == Staggering::XFace && !periodic_x ? nx + 1 : nx; }
  [[nodiscard]] int nodes_z(Staggering s) const { return s == Staggering::ZFace && !periodic_z ? nz + 1 : nz; }
  [[nodiscard]] std::size_t nodes(Staggering s) const {
    return static_cast<std::size_t>(nodes_x(s)) * static_cast<std::size_t>(nodes_z(s));
  }
  [[nodiscard]] std::size_t node(Staggering s, int i, int k) const {
    return static_cast<std::size_t>(k) * static_cast<std::size_t>(nodes_x(s)) + static_cast<std::size_t>(i);
  }
  // Node offsets from the cell corner, in cells.
  [[nodiscard]] static double offset_x(Staggering s) { return s == Staggering::XFace ? 0.0 : 0.5; }
  [[nodiscard]] static double offset_z(Staggering s) { return s == Staggering::ZFace ? 0.0 : 0.5; }
  [[nodiscard]] double node_x(Staggering s, int i) const { return x0 + (i + offset_x(s)) * dx; }
  [[nodiscard]] double node_z(Staggering s, int k) const { return z0 + (k + offset_z(s)) * dx; }
};

// A grid of cells of side `spacing` from the corner (x_min, z_min) that covers [x_min, x_max] x
// [z_min, z_max]. When periodic, the cells tile the period exactly (the side is the period over a
// whole number of cells).
Grid cover(double x_min, double x_max, double z_min, double z_max, double spacing, bool periodic_x);

}  // namespace gs::mesh
