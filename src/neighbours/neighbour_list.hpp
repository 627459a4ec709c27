#pragma once
// Cell-linked neighbour search with a Verlet skin.
//
// build() sorts the particles by cell (cells at least as wide as the search radius, numbered
// column by column in x) so that neighbours sit close in memory, then stores a half pair list:
// every interacting pair (a, b) once, at the particle a that comes first in the half stencil
// (same cell with b > a, the cell above, and the three cells of the next column).
// The list stays valid while no particle has moved more than half the skin.
//
// A checkpoint holds the cells, pairs and smoothing scales of the last build (the particles are still in
// the order that build sorted them into), so that a resumed run sums exactly as the uninterrupted one.
//
// Pairs are grouped in blocks of whole cell columns. A pair stored in block k touches only
// blocks k and k+1 (cyclically when periodic), so even blocks and then odd blocks can be
// processed in parallel without races: each pair is evaluated once, and the order of the sums
// does not depend on the number of threads.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "io/checkpoint.hpp"
#include "neighbours/domain.hpp"
#include "particles/particle_set.hpp"

namespace gs {

class NeighbourList {
 public:
  // support: kernel support radius (2h); skin: extra search radius as a fraction of it.
  NeighbourList(double support, double skin);

  // Porous media: from the next build on, each particle's smoothing length is h/sqrt(phi) (at most
  // max_scale h), fixed at each build from the particle's porosity; a pair's is the mean of its two.
  // Cells widen by max_scale; pairs are kept within radius() times their mean scale.
  void scale_smoothing_with_porosity(double max_scale);
  // Rebuilds cells and pairs. Reorders the particle set (the indices change).
  void build(ParticleSet& ps, const Domain& domain);
  // Throws std::invalid_argument when a periodic period of domain is shorter than three cells (each
  // the search radius times the largest smoothing scale): the cells of a period must not see a
  // neighbour cell twice. build() throws the same.
  void check_periodic_domain(const Domain& domain) const;
  // Tells the list how far particles may have moved since the last call (an upper bound).
  void add_displacement(double max_step_displacement) {
    moved_ += max_step_displacement;
    last_step_ = max_step_displacement;
  }
  // A further displacement within the same step (e.g. particle shifting after the scheme's move).
  void add_displacement_within_step(double max_displacement) {
    moved_ += max_displacement;
    last_step_ += max_displacement;
  }
  // True when the next step, if it moves particles as far as the last one did, could bring
  // two particles from outside the search radius to within the support.
  [[nodiscard]] bool needs_rebuild() const { return !built_ || moved_ + last_step_ > 0.5 * (radius_ - support_); }
  [[nodiscard]] bool built() const { return built_; }

  [[nodiscard]] double support() const { return support_; }
  // Per particle (sorted order) h_a / h of the last build; empty when the smoothing length is uniform.
  [[nodiscard]] const std::vector<double>& smoothing_scale() const { return scale_; }
  // The largest h_a / h a particle can have (1 when the smoothing length is uniform).
  [[nodiscard]] double largest_smoothing_scale() const { return max_scale_; }
  [[nodiscard]] double radius() const { return radius_; }
  [[nodiscard]] const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  [[nodiscard]] const std::vector<std::uint32_t>& partners() const { return partners_; }
  // Particle index ranges of the blocks: block k is [block_begin[k], block_begin[k+1]).
  [[nodiscard]] const std::vector<std::uint32_t>& block_begin() const { return block_begin_; }
  [[nodiscard]] std::size_t builds() const { return builds_; }
  // The reordering of the last build: new index i held old index last_order()[i]. Arrays that a
  // scheme keeps from step to step must be permuted with it.
  [[nodiscard]] const std::vector<std::uint32_t>& last_order() const { return order_; }
  // One column of doubles that build() permutes the particles through and leaves holding nothing of
  // use: arrays kept in particle order may permute themselves through it after a build.
  [[nodiscard]] std::vector<double>& scratch() { return scratch_; }
  [[nodiscard]] std::size_t pair_count() const { return partners_.size(); }
  [[nodiscard]] std::size_t bytes() const;

  void save(io::CheckpointWriter& w) const;
  // Restores the list that save() saw, for particles in the order they then had (their count and
  // kinds unchanged since). Throws std::runtime_error if the checkpoint's cells or pairs do not fit them.
  void load(const io::CheckpointReader& r, const ParticleSet& ps, const Domain& domain);

  // Calls f(b) for every particle b whose cell lies within one cell of the point (x, z); the caller
  // checks the distance (use Domain::wrap_dx and wrap_dz). Valid for distances up to support() times the largest
  // smoothing scale.
  template <class Fn>
  void for_each_candidate(double x, double z, const Domain& domain, Fn&& f) const;

 private:
  // The cells that tile a period exactly, at least three (else std::invalid_argument).
  [[nodiscard]] int periodic_cells(double period, const char* what) const;
  [[nodiscard]] int column_of(double x) const;
  [[nodiscard]] int row_of(double z) const;
  void sort_by_cell(ParticleSet& ps, const Domain& domain);
  void build_pairs(const ParticleSet& ps, const Domain& domain);
  void build_blocks();
  template <class Fn>
  void for_each_forward_candidate(std::uint32_t a, int col, int row, Fn&& f) const;

  double support_, radius_;
  double max_scale_ = 1.0;  // largest h_a / h (scale_smoothing_with_porosity)
  bool scaled_ = false;
  bool built_ = false;
  double moved_ = 0.0, last_step_ = 0.0;
  std::size_t builds_ = 0;
  bool periodic_ = false, periodic_z_ = false;
  double x0_ = 0.0, z0_ = 0.0, cell_x_ = 1.0, cell_z_ = 1.0;
  int ncol_ = 1, nrow_ = 1;
  std::vector<std::uint32_t> cell_start_;  // size ncol*nrow + 1
  std::vector<std::uint32_t> fill_;        // the counting sort's next slot per cell
  std::vector<std::uint32_t> offsets_, partners_, block_begin_;
  std::vector<std::uint32_t> order_;
  std::vector<double> scratch_;  // the permutation's column (scratch())
  std::vector<double> scale_;    // h_a / h per particle when scaled_
};

template <class Fn>
void NeighbourList::for_each_candidate(double x, double z, const Domain& domain, Fn&& f) const {
  const int c = column_of(domain.wrap_x(x));
  const int r = row_of(domain.wrap_z(z));
  for (int dc = -1; dc <= 1; ++dc) {
    int cc = c + dc;
    if (periodic_) {
      cc = (cc + ncol_) % ncol_;
    } else if (cc < 0 || cc >= ncol_) {
      continue;
    }
    for (int dr = -1; dr <= 1; ++dr) {
      int rr = r + dr;
      if (periodic_z_)
        rr = (rr + nrow_) % nrow_;
      else if (rr < 0 || rr >= nrow_)
        continue;
      const std::uint32_t cell = static_cast<std::uint32_t>(cc * nrow_ + rr);
      for (std::uint32_t b = cell_start_[cell]; b < cell_start_[cell + 1]; ++b) f(b);
    }
  }
}

}  // namespace gs
