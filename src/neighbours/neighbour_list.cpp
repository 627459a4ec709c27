#include "neighbours/neighbour_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gs {

namespace {
// Only pairs with a fluid particle contribute: wall and inflow particles solve no momentum equation,
// and wall density changes only through fluid.
bool interacts(Kind a, Kind b) { return a == Kind::Fluid || b == Kind::Fluid; }
constexpr int max_blocks = 16;
}  // namespace

NeighbourList::NeighbourList(double support, double skin) : support_(support), radius_(support * (1.0 + skin)) {
  if (!(support > 0.0) || !(skin >= 0.0))
    throw std::invalid_argument("NeighbourList: support must be > 0 and skin >= 0");
}

void NeighbourList::scale_smoothing_with_porosity(double max_scale) {
  if (!(max_scale >= 1.0)) throw std::invalid_argument("NeighbourList: the largest smoothing scale must be >= 1");
  scaled_ = true;
  max_scale_ = max_scale;
  built_ = false;
}

int NeighbourList::periodic_cells(double period, const char* what) const {
  const double cell = radius_ * max_scale_;
  const int n = static_cast<int>(std::floor(period / cell));
  if (n < 3)
    throw std::invalid_argument(fmt::format(
        "periodic {} {:.6g} m is shorter than three neighbour-search radii ({:.6g} m)", what, period, 3 * cell));
  return n;
}

void NeighbourList::check_periodic_domain(const Domain& domain) const {
  if (domain.periodic_x) (void)periodic_cells(domain.period(), "length");
  if (domain.periodic_z) (void)periodic_cells(domain.period_z(), "height");
}

int NeighbourList::column_of(double x) const {
  const int c = static_cast<int>(std::floor((x - x0_) / cell_x_));
  return std::clamp(c, 0, ncol_ - 1);
}

int NeighbourList::row_of(double z) const {
  const int r = static_cast<int>(std::floor((z - z0_) / cell_z_));
  return std::clamp(r, 0, nrow_ - 1);
}

void NeighbourList::build(ParticleSet& ps, const Domain& domain) {
  const std::size_t n = ps.size();
  if (n >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("NeighbourList: too many particles");
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, zmin = xmin, zmax = -xmin;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, ps.x[i]);
    xmax = std::max(xmax, ps.x[i]);
    zmin = std::min(zmin, ps.z[i]);
    zmax = std::max(zmax, ps.z[i]);
  }
  if (n == 0) xmin = xmax = zmin = zmax = 0.0;
  periodic_ = domain.periodic_x;
  const double cell = radius_ * max_scale_;
  if (periodic_) {
    ncol_ = periodic_cells(domain.period(), "length");
    x0_ = domain.x_min;
    cell_x_ = domain.period() / ncol_;
  } else {
    x0_ = xmin;
    cell_x_ = cell;
    ncol_ = static_cast<int>(std::floor((xmax - xmin) / cell)) + 1;
  }
  periodic_z_ = domain.periodic_z;
  if (periodic_z_) {
    if (!periodic_) throw std::invalid_argument("NeighbourList: a domain periodic in z must be periodic in x");
    nrow_ = periodic_cells(domain.period_z(), "height");
    z0_ = domain.z_min;
    cell_z_ = domain.period_z() / nrow_;
  } else {
    z0_ = zmin;
    cell_z_ = cell;
    nrow_ = static_cast<int>(std::floor((zmax - zmin) / cell)) + 1;
  }
  if (static_cast<double>(ncol_) * nrow_ > 1e9)
    throw std::runtime_error("NeighbourList: particles spread over too many cells");

  sort_by_cell(ps, domain);
  scale_.clear();
  if (scaled_) {
    scale_.resize(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) scale_[i] = std::min(max_scale_, 1.0 / std::sqrt(ps.phi[i]));
  }
  build_pairs(ps, domain);
  build_blocks();
  moved_ = 0.0;
  built_ = true;
  ++builds_;
}

void NeighbourList::save(io::CheckpointWriter& w) const {
  w.count("built", built_ ? 1 : 0);
  w.count("builds", builds_);
  w.real("moved", moved_);
  w.real("last_step", last_step_);
  w.reals("cells",
          std::vector<double>{x0_, z0_, cell_x_, cell_z_, static_cast<double>(ncol_), static_cast<double>(nrow_)});
  w.ids("cell_start", cell_start_);
  w.ids("offsets", offsets_);
  w.ids("partners", partners_);
  w.reals("scale", scale_);
}

void NeighbourList::load(const io::CheckpointReader& r, const ParticleSet& ps, const Domain& domain) {
  built_ = r.count("built") != 0;
  builds_ = r.count("builds");
  moved_ = r.real("moved");
  last_step_ = r.real("last_step");
  if (!built_) return;
  const std::vector<double> cells = r.reals("cells");
  cell_start_ = r.ids("cell_start");
  offsets_ = r.ids("offsets");
  partners_ = r.ids("partners");
  scale_ = r.reals("scale");
  const std::size_t n = ps.size();
  const auto not_of_its_particles = [&](const char* why) {
    return std::runtime_error(fmt::format("{}: the checkpoint's neighbour list is not of its {} particles: {}",
                                          r.path().string(), n, why));
  };
  if (cells.size() != 6) throw not_of_its_particles("its cells are not six values");
  periodic_ = domain.periodic_x;
  periodic_z_ = domain.periodic_z;
  x0_ = cells[0];
  z0_ = cells[1];
  cell_x_ = cells[2];
  cell_z_ = cells[3];
  ncol_ = static_cast<int>(cells[4]);
  nrow_ = static_cast<int>(cells[5]);
  if (ncol_ < 1 || nrow_ < 1 || cell_start_.size() != static_cast<std::size_t>(ncol_) * nrow_ + 1 ||
      cell_start_.front() != 0 || cell_start_.back() != n || !std::is_sorted(cell_start_.begin(), cell_start_.end()))
    throw not_of_its_particles("its cells do not hold them");
  if (offsets_.size() != n + 1 || offsets_.front() != 0 || offsets_.back() != partners_.size() ||
      !std::is_sorted(offsets_.begin(), offsets_.end()))
    throw not_of_its_particles("its pair offsets do not fit them");
  if (std::any_of(partners_.begin(), partners_.end(), [&](std::uint32_t b) { return b >= n; }))
    throw not_of_its_particles("a pair names a particle beyond them");
  if (scale_.size() != (scaled_ ? n : 0)) throw not_of_its_particles("its smoothing scales are not one a particle");
  order_.clear();
  build_blocks();
}

void NeighbourList::sort_by_cell(ParticleSet& ps, const Domain& domain) {
  const std::size_t n = ps.size();
  const std::size_t ncell = static_cast<std::size_t>(ncol_) * nrow_;
  auto cell_of = [&](std::size_t i) {
    return static_cast<std::uint32_t>(column_of(domain.wrap_x(ps.x[i])) * nrow_ + row_of(domain.wrap_z(ps.z[i])));
  };
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] != Kind::Removed) ++cell_start_[cell_of(i) + 1];
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  // Stable counting sort: particles keep their relative order inside a cell (determinism). Removed
  // particles are left out, so the set shrinks.
  order_.resize(cell_start_.back());
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] != Kind::Removed) order_[fill_[cell_of(i)]++] = static_cast<std::uint32_t>(i);
  ps.permute(order_, scratch_);
}

void NeighbourList::build_blocks() {
  // Split the columns into an even number of blocks of similar work (pairs plus particles). With
  // fewer than four blocks there is no parallelism to gain: one serial block.
  const std::uint32_t n = cell_start_.back();
  int nblocks = std::min(max_blocks, ncol_ - ncol_ % 2);
  if (nblocks < 4) nblocks = 1;
  auto work_before = [&](int col) {
    const std::uint32_t i = cell_start_[static_cast<std::size_t>(col) * nrow_];
    return static_cast<double>(offsets_[i]) + i;
  };
  const double total = static_cast<double>(offsets_[n]) + n;
  block_begin_.assign(1, 0);
  int col = 0;
  for (int k = 1; k < nblocks; ++k) {
    const double target = total * k / nblocks;
    const int last_allowed = ncol_ - (nblocks - k);  // leave at least one column per remaining block
    int c = col + 1;
    while (c < last_allowed && work_before(c) < target) ++c;
    block_begin_.push_back(cell_start_[static_cast<std::size_t>(c) * nrow_]);
    col = c;
  }
  block_begin_.push_back(n);
}

template <class Fn>
void NeighbourList::for_each_forward_candidate(std::uint32_t a, int col, int row, Fn&& f) const {
  auto cell_range = [&](int c, int r, std::uint32_t from) {
    if (periodic_z_) r = (r + nrow_) % nrow_;
    if (r < 0 || r >= nrow_) return;
    const std::size_t cell = static_cast<std::size_t>(c) * nrow_ + r;
    for (std::uint32_t b = std::max(from, cell_start_[cell]); b < cell_start_[cell + 1]; ++b) f(b);
  };
  cell_range(col, row, a + 1);  // same cell, later particles
  cell_range(col, row + 1, 0);  // the cell above
  int next = col + 1;
  if (next == ncol_) {
    if (!periodic_) return;
    next = 0;
  }
  for (int r = row - 1; r <= row + 1; ++r) cell_range(next, r, 0);
}

void NeighbourList::build_pairs(const ParticleSet& ps, const Domain& domain) {
  const std::size_t n = ps.size();
  const double r2max = radius_ * radius_;
  const int ncell = ncol_ * nrow_;
  offsets_.assign(n + 1, 0);
  // Calls visit(a, col, row) for every particle, cell by cell.
  auto for_each_particle = [&](auto&& visit) {
#pragma omp parallel for schedule(static)
    for (int c = 0; c < ncell; ++c)
      for (std::uint32_t a = cell_start_[c]; a < cell_start_[c + 1]; ++a) visit(a, c / nrow_, c % nrow_);
  };
  auto partners_of = [&](std::uint32_t a, int col, int row, auto&& emit) {
    for_each_forward_candidate(a, col, row, [&](std::uint32_t b) {
      if (!interacts(ps.kind[a], ps.kind[b])) return;
      const double dx = domain.wrap_dx(ps.x[a] - ps.x[b]);
      const double dz = domain.wrap_dz(ps.z[a] - ps.z[b]);
      const double sab = scaled_ ? 0.5 * (scale_[a] + scale_[b]) : 1.0;
      if (dx * dx + dz * dz < r2max * sab * sab) emit(b);
    });
  };
  for_each_particle([&](std::uint32_t a, int col, int row) {
    std::uint32_t count = 0;
    partners_of(a, col, row, [&](std::uint32_t) { ++count; });
    offsets_[a + 1] = count;
  });
  for (std::size_t a = 0; a < n; ++a) offsets_[a + 1] += offsets_[a];
  // Grow by a small margin, not the doubling of std::vector::resize: the list is the largest array.
  if (offsets_[n] > partners_.capacity()) partners_.reserve(offsets_[n] + offsets_[n] / 16);
  partners_.resize(offsets_[n]);
  for_each_particle([&](std::uint32_t a, int col, int row) {
    std::uint32_t k = offsets_[a];
    partners_of(a, col, row, [&](std::uint32_t b) { partners_[k++] = b; });
  });
}

std::size_t NeighbourList::bytes() const {
  return sizeof(std::uint32_t) * (cell_start_.capacity() + fill_.capacity() + offsets_.capacity() +
                                   partners_.capacity() + block_begin_.capacity() + order_.capacity()) +
         sizeof(double) * (scratch_.capacity() + scale_.capacity());
}

}  // namespace gs
