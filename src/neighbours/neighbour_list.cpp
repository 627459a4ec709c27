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
// Copies a position array, growing by a small margin as the list's own arrays do.
void keep_copy(const std::vector<double>& from, std::vector<double>& to) {
  if (from.size() > to.capacity()) to.reserve(from.size() + from.size() / 16);
  to.assign(from.begin(), from.end());
}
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
  keep_copy(ps.x, x_built_);
  keep_copy(ps.z, z_built_);
  moved_ = 0.0;
  built_ = true;
  ++builds_;
}

void NeighbourList::save(io::CheckpointWriter& w) const {
  w.count("built", built_ ? 1 : 0);
  w.count("builds", builds_);
  w.real("moved", moved_);
  w.real("last_step", last_step_);
  // The cells as laid out over the particles before the build dropped the removed ones.
  w.reals("cells",
          std::vector<double>{x0_, z0_, cell_x_, cell_z_, static_cast<double>(ncol_), static_cast<double>(nrow_)});
  w.reals("x", x_built_);
  w.reals("z", z_built_);
  w.reals("scale", scale_);
}

void NeighbourList::load(const io::CheckpointReader& r, ParticleSet& ps, const Domain& domain) {
  built_ = r.count("built") != 0;
  builds_ = r.count("builds");
  moved_ = r.real("moved");
  last_step_ = r.real("last_step");
  if (!built_) return;
  const std::vector<double> cells = r.reals("cells");
  x_built_ = r.reals("x");
  z_built_ = r.reals("z");
  scale_ = r.reals("scale");
  const std::size_t n = ps.size();
  if (cells.size() != 6 || x_built_.size() != n || z_built_.size() != n || scale_.size() != (scaled_ ? n : 0))
    throw std::runtime_error(
        fmt::format("{}: the checkpoint's neighbour list is not of its {} particles", r.path().string(), n));
  periodic_ = domain.periodic_x;
  periodic_z_ = domain.periodic_z;
  x0_ = cells[0];
  z0_ = cells[1];
  cell_x_ = cells[2];
  cell_z_ = cells[3];
  ncol_ = static_cast<int>(cells[4]);
  nrow_ = static_cast<int>(cells[5]);
  // Sorting the particles at the positions of the last build leaves them where they are (the sort is
  // stable), so that the pairs come out as that build found them.
  std::swap(ps.x, x_built_);
  std::swap(ps.z, z_built_);
  sort_by_cell(ps, domain);
  bool in_order = order_.size() == n;
  for (std::size_t i = 0; in_order && i < n; ++i) in_order = order_[i] == i;
  if (in_order) build_pairs(ps, domain);
  std::swap(ps.x, x_built_);
  std::swap(ps.z, z_built_);
  if (!in_order)
    throw std::runtime_error(
        fmt::format("{}: the particles are not in the order of the checkpoint's neighbour list", r.path().string()));
  build_blocks();
}

void NeighbourList::sort_by_cell(ParticleSet& ps, const Domain& domain) {
  const std::size_t n = ps.size();
  const std::size_t ncell = static_cast<std::size_t>(ncol_) * nrow_;
  constexpr auto removed = std::numeric_limits<std::uint32_t>::max();
  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] == Kind::Removed) {
      cell_of_[i] = removed;
      continue;
    }
    const auto c =
        static_cast<std::uint32_t>(column_of(domain.wrap_x(ps.x[i])) * nrow_ + row_of(domain.wrap_z(ps.z[i])));
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  // Stable counting sort: particles keep their relative order inside a cell (determinism). Removed
  // particles are left out, so the set shrinks.
  order_.resize(cell_start_.back());
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (cell_of_[i] != removed) order_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  ps.permute(order_, scratch_, id_scratch_);
  cell_of_.resize(order_.size());
  for (std::size_t c = 0; c < ncell; ++c)
    for (std::uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) cell_of_[i] = static_cast<std::uint32_t>(c);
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
  offsets_.assign(n + 1, 0);
  auto visit = [&](std::uint32_t a, auto&& emit) {
    const int col = static_cast<int>(cell_of_[a]) / nrow_;
    const int row = static_cast<int>(cell_of_[a]) % nrow_;
    for_each_forward_candidate(a, col, row, [&](std::uint32_t b) {
      if (!interacts(ps.kind[a], ps.kind[b])) return;
      const double dx = domain.wrap_dx(ps.x[a] - ps.x[b]);
      const double dz = domain.wrap_dz(ps.z[a] - ps.z[b]);
      const double sab = scaled_ ? 0.5 * (scale_[a] + scale_[b]) : 1.0;
      if (dx * dx + dz * dz < r2max * sab * sab) emit(b);
    });
  };
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    std::uint32_t count = 0;
    visit(static_cast<std::uint32_t>(a), [&](std::uint32_t) { ++count; });
    offsets_[a + 1] = count;
  }
  for (std::size_t a = 0; a < n; ++a) offsets_[a + 1] += offsets_[a];
  // Grow by a small margin, not the doubling of std::vector::resize: the list is the largest array.
  if (offsets_[n] > partners_.capacity()) partners_.reserve(offsets_[n] + offsets_[n] / 16);
  partners_.resize(offsets_[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    std::uint32_t k = offsets_[a];
    visit(static_cast<std::uint32_t>(a), [&](std::uint32_t b) { partners_[k++] = b; });
  }
}

std::size_t NeighbourList::bytes() const {
  return sizeof(std::uint32_t) *
             (cell_start_.capacity() + fill_.capacity() + cell_of_.capacity() + offsets_.capacity() +
              partners_.capacity() + block_begin_.capacity() + order_.capacity() + id_scratch_.capacity()) +
         sizeof(double) * (scratch_.capacity() + scale_.capacity() + x_built_.capacity() + z_built_.capacity());
}

}  // namespace gs
