#pragma once
// The one interface between particles and the background mesh: particle quantities to mesh nodes
// (cell centres or faces) and mesh fields back to points.
//
// Particle to mesh: particle a weighs on a node with q_a N(dx/(s_a dx)) N(dz/(s_a dx)) / s_a^2, where N
// is the quadratic B-spline (support 1.5 cells either side; the N of a row of nodes sum to one), q_a
// the particle's weight (e.g. its volume) and s_a its support scale (1, or 1/sqrt(phi) where porous
// particles space out). Three transfers:
//   spread: sum_a q_a N_a / dx^2, a density per unit area (of volumes: the fill fraction of a cell);
//   mean:   sum_a q_a N_a f_a / sum_a q_a N_a, whose weights are those of smooth() below (adjoint);
//   fit:    moving least squares, the value at the node of the weighted least-squares plane through
//           the particles' values, exact for linear fields; where the particles near a node do not
//           determine a plane, their weighted mean; 0 where none weighs.
// Mesh to point: bilinear interpolation (interpolate) or the B-spline weights (smooth) of the node
// field, both exact for linear fields.
// Nodes gather from the particles binned in nearby cells, so transfers are race-free in parallel
// and independent of the thread count.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/grid.hpp"

namespace gs::mesh {

// Quadratic B-spline of r in cells.
inline double bspline2(double r) {
  r = r < 0.0 ? -r : r;
  if (r < 0.5) return 0.75 - r * r;
  if (r < 1.5) return 0.5 * (1.5 - r) * (1.5 - r);
  return 0.0;
}

class ParticleTransfer {
 public:
  // Bins the particles on the grid; the spans must outlive the transfers. scale may be empty (all 1).
  // Particles outside the grid take part in no transfer.
  void bin(const Grid& grid, std::span<const double> x, std::span<const double> z, std::span<const double> scale);
  // The transfers, fused so that each node's particles are visited once: spread of two weights; the
  // mean of one field with the fits of up to two others (empty fields are skipped).
  void spread_two(Staggering s, std::span<const double> qa, std::span<const double> qb, std::vector<double>& out_a,
                  std::vector<double>& out_b) const;
  void mean_and_fits(Staggering s, std::span<const double> q, std::span<const double> mean_of,
                     std::vector<double>& mean_out, const std::array<std::span<const double>, 2>& fit_of,
                     const std::array<std::vector<double>*, 2>& fit_out) const;
  // fit at one node.
  [[nodiscard]] double fit_node(Staggering s, int i, int k, std::span<const double> q, std::span<const double> f) const;
  [[nodiscard]] double interpolate(Staggering s, const std::vector<double>& field, double x, double z) const;
  // The same with the B-spline weights of the transfers at scale 1 (the transpose of spread's weights
  // for particles of scale 1; exact for linear fields away from the grid's edges, renormalised at them).
  [[nodiscard]] double smooth(Staggering s, const std::vector<double>& field, double x, double z) const;
  [[nodiscard]] const Grid& grid() const { return grid_; }
  // The largest support scale of the particles binned.
  [[nodiscard]] double max_scale() const { return max_scale_; }

 private:
  // Calls f(a, weight N_a) for every particle a that weighs on node (i, k) of staggering s.
  template <class F>
  void for_each_near(Staggering s, int i, int k, F&& f) const;

  Grid grid_;
  std::span<const double> x_, z_, scale_;
  double max_scale_ = 1.0;
  std::vector<std::uint32_t> cell_start_, sorted_, cell_of_, next_;
  std::vector<double> cell_scale_;  // the largest support scale of the particles in each cell (0: empty)
};

}  // namespace gs::mesh
