#include "mesh/particle_transfer.hpp"

#include <algorithm>
#include <cmath>

namespace gs::mesh {

void ParticleTransfer::bin(const Grid& grid, std::span<const double> x, std::span<const double> z,
                           std::span<const double> scale) {
  grid_ = grid;
  x_ = x;
  z_ = z;
  scale_ = scale;
  max_scale_ = scale.empty() ? 1.0 : std::max(1.0, *std::max_element(scale.begin(), scale.end()));
  const std::size_t n = x.size(), cells = grid.cells();
  const auto outside = static_cast<std::uint32_t>(cells);
  cell_of_.resize(n);
  cell_start_.assign(cells + 2, 0);
  for (std::size_t a = 0; a < n; ++a) {
    const double fx = std::floor((x[a] - grid.x0) / grid.dx), fz = std::floor((z[a] - grid.z0) / grid.dx);
    const int i = std::isfinite(fx) && std::abs(fx) < 1e9 ? grid.column(static_cast<int>(fx)) : -1;
    const int k = std::isfinite(fz) && std::abs(fz) < 1e9 ? grid.row(static_cast<int>(fz)) : -1;
    cell_of_[a] = i >= 0 && k >= 0 ? static_cast<std::uint32_t>(grid.cell(i, k)) : outside;
    ++cell_start_[cell_of_[a] + 1];
  }
  for (std::size_t c = 0; c <= cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  next_.assign(cell_start_.begin(), cell_start_.end() - 1);  // reused: no allocation once sized
  for (std::size_t a = 0; a < n; ++a) sorted_[next_[cell_of_[a]]++] = static_cast<std::uint32_t>(a);
  cell_scale_.assign(cells + 1, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    cell_scale_[cell_of_[a]] = std::max(cell_scale_[cell_of_[a]], scale.empty() ? 1.0 : scale[a]);
}

template <class F>
void ParticleTransfer::for_each_near(Staggering s, int i, int k, F&& f) const {
  const Grid& g = grid_;
  const double xn = g.node_x(s, i), zn = g.node_z(s, k), reach = 1.5 * max_scale_ * g.dx;
  const int i0 = static_cast<int>(std::floor((xn - reach - g.x0) / g.dx));
  int i1 = static_cast<int>(std::floor((xn + reach - g.x0) / g.dx));
  if (g.periodic_x) i1 = std::min(i1, i0 + g.nx - 1);  // each column once
  int k0 = static_cast<int>(std::floor((zn - reach - g.z0) / g.dx));
  int k1 = static_cast<int>(std::floor((zn + reach - g.z0) / g.dx));
  if (g.periodic_z) {
    k1 = std::min(k1, k0 + g.nz - 1);  // each row once
  } else {
    k0 = std::max(0, k0);
    k1 = std::min(g.nz - 1, k1);
  }
  const double period = g.nx * g.dx, period_z = g.nz * g.dx, inv_dx = 1.0 / g.dx;
  // How far (in cells) the node lies outside cell ii or kk along one axis; along a periodic axis the
  // nearest image is not the window's, so no cell is passed over there.
  const auto gap = [](bool periodic, double node, int cell) {
    return periodic ? 0.0 : std::max({0.0, cell - node, node - (cell + 1)});
  };
  const double fxn = (xn - g.x0) * inv_dx, fzn = (zn - g.z0) * inv_dx;
  for (int ii = i0; ii <= i1; ++ii) {
    const int col = g.column(ii);
    if (col < 0) continue;
    const double gap_x = gap(g.periodic_x, fxn, ii);
    for (int kk = k0; kk <= k1; ++kk) {
      const std::size_t c = g.cell(col, g.row(kk));
      // No particle of the cell reaches the node: its B-spline weights, 1.5 s_a cells wide, are all 0.
      const double reach_c = 1.5 * cell_scale_[c];
      if (gap_x >= reach_c || gap(g.periodic_z, fzn, kk) >= reach_c) continue;
      for (std::uint32_t n = cell_start_[c]; n < cell_start_[c + 1]; ++n) {
        const std::uint32_t a = sorted_[n];
        double ddx = x_[a] - xn;
        if (g.periodic_x) ddx -= period * std::round(ddx / period);
        const double sa = scale_.empty() ? 1.0 : scale_[a], inv_s = 1.0 / sa;
        const double wx = bspline2(ddx * inv_dx * inv_s);
        if (wx == 0.0) continue;
        double ddz = z_[a] - zn;
        if (g.periodic_z) ddz -= period_z * std::round(ddz / period_z);
        const double wz = bspline2(ddz * inv_dx * inv_s);
        if (wz == 0.0) continue;
        f(a, wx * wz * inv_s * inv_s, ddx * inv_dx, ddz * inv_dx);
      }
    }
  }
}

namespace {

// Weighted moments of the offsets (in cells) and of one field's values, for a linear fit at a node.
struct Moments {
  double s0 = 0, sx = 0, sz = 0, sxx = 0, sxz = 0, szz = 0;
  void add(double w, double ex, double ez) {
    s0 += w;
    sx += w * ex;
    sz += w * ez;
    sxx += w * ex * ex;
    sxz += w * ex * ez;
    szz += w * ez * ez;
  }
};
struct FieldMoments {
  double f0 = 0, fx = 0, fz = 0;
  void add(double wf, double ex, double ez) {
    f0 += wf;
    fx += wf * ex;
    fz += wf * ez;
  }
};

// c0 of [s0 sx sz; sx sxx sxz; sz sxz szz] c = [f0 fx fz] by Cramer's rule; the weighted mean where the
// particles do not determine a plane; 0 without weight.
double linear_fit(const Moments& m, const FieldMoments& f) {
  if (!(m.s0 > 0.0)) return 0.0;
  const double m00 = m.sxx * m.szz - m.sxz * m.sxz, m01 = m.sx * m.szz - m.sxz * m.sz,
               m02 = m.sx * m.sxz - m.sxx * m.sz;
  const double det = m.s0 * m00 - m.sx * m01 + m.sz * m02;
  if (det > 1e-3 * m.s0 * m.s0 * m.s0)
    return (f.f0 * m00 - m.sx * (f.fx * m.szz - m.sxz * f.fz) + m.sz * (f.fx * m.sxz - m.sxx * f.fz)) / det;
  return f.f0 / m.s0;
}

}  // namespace

double ParticleTransfer::fit_node(Staggering s, int i, int k, std::span<const double> q,
                                  std::span<const double> f) const {
  Moments m;
  FieldMoments fm;
  for_each_near(s, i, k, [&](std::uint32_t a, double N, double ex, double ez) {
    const double w = q[a] * N;
    m.add(w, ex, ez);
    fm.add(w * f[a], ex, ez);
  });
  return linear_fit(m, fm);
}

void ParticleTransfer::mean_and_fits(Staggering s, std::span<const double> q, std::span<const double> mean_of,
                                     std::vector<double>& mean_out,
                                     const std::array<std::span<const double>, 2>& fit_of,
                                     const std::array<std::vector<double>*, 2>& fit_out) const {
  const int nx = grid_.nodes_x(s), nz = grid_.nodes_z(s);
  mean_out.resize(grid_.nodes(s));
  for (std::size_t j = 0; j < 2; ++j)
    if (!fit_of[j].empty()) fit_out[j]->resize(grid_.nodes(s));
  const bool fit0 = !fit_of[0].empty(), fit1 = !fit_of[1].empty();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      Moments m;
      FieldMoments f0, f1;
      double mean = 0.0;
      for_each_near(s, i, k, [&](std::uint32_t a, double N, double ex, double ez) {
        const double w = q[a] * N;
        mean += w * mean_of[a];
        m.add(w, ex, ez);
        if (fit0) f0.add(w * fit_of[0][a], ex, ez);
        if (fit1) f1.add(w * fit_of[1][a], ex, ez);
      });
      const std::size_t node = grid_.node(s, i, k);
      mean_out[node] = m.s0 > 0.0 ? mean / m.s0 : 0.0;
      if (fit0) (*fit_out[0])[node] = linear_fit(m, f0);
      if (fit1) (*fit_out[1])[node] = linear_fit(m, f1);
    }
}

void ParticleTransfer::spread_two(Staggering s, std::span<const double> qa, std::span<const double> qb,
                                  std::vector<double>& out_a, std::vector<double>& out_b) const {
  const int nx = grid_.nodes_x(s), nz = grid_.nodes_z(s);
  out_a.resize(grid_.nodes(s));
  out_b.resize(grid_.nodes(s));
  const double inv_area = 1.0 / (grid_.dx * grid_.dx);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      double sa = 0.0, sb = 0.0;
      for_each_near(s, i, k, [&](std::uint32_t a, double w, double, double) {
        sa += qa[a] * w;
        sb += qb[a] * w;
      });
      out_a[grid_.node(s, i, k)] = sa * inv_area;
      out_b[grid_.node(s, i, k)] = sb * inv_area;
    }
}

double ParticleTransfer::smooth(Staggering s, const std::vector<double>& field, double x, double z) const {
  const Grid& g = grid_;
  const int nx = g.nodes_x(s), nz = g.nodes_z(s);
  const double fx = (x - g.x0) / g.dx - Grid::offset_x(s), fz = (z - g.z0) / g.dx - Grid::offset_z(s);
  constexpr double reach = 1.5;
  const int i0 = static_cast<int>(std::ceil(fx - reach)), i1 = static_cast<int>(std::floor(fx + reach));
  const int k0 = static_cast<int>(std::ceil(fz - reach)), k1 = static_cast<int>(std::floor(fz + reach));
  double sum = 0.0, weight = 0.0;
  for (int k = k0; k <= k1; ++k) {
    const int kk = g.periodic_z ? ((k % nz) + nz) % nz : k;
    if (kk < 0 || kk >= nz) continue;
    const double wz = bspline2(fz - k);
    if (wz == 0.0) continue;
    for (int i = i0; i <= i1; ++i) {
      int ii = i;
      if (g.periodic_x)
        ii = ((i % nx) + nx) % nx;
      else if (i < 0 || i >= nx)
        continue;
      const double w = wz * bspline2(fx - i);
      sum += w * field[g.node(s, ii, kk)];
      weight += w;
    }
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

double ParticleTransfer::interpolate(Staggering s, const std::vector<double>& field, double x, double z) const {
  const Grid& g = grid_;
  const int nx = g.nodes_x(s), nz = g.nodes_z(s);
  const double fx = (x - g.x0) / g.dx - Grid::offset_x(s), fz = (z - g.z0) / g.dx - Grid::offset_z(s);
  // The lower node, the upper node and the fraction along one axis of n nodes; outside a non-periodic
  // grid, linear extrapolation from the edge pair.
  struct Span {
    int lo, hi;
    double t;
  };
  auto span = [](double f, int n, bool periodic) {
    int lo = static_cast<int>(std::floor(f));
    if (periodic) {
      lo = ((lo % n) + n) % n;
      return Span{lo, (lo + 1) % n, f - std::floor(f)};
    }
    lo = std::clamp(lo, 0, std::max(0, n - 2));
    return Span{lo, std::min(lo + 1, n - 1), f - lo};
  };
  const Span sx = span(fx, nx, g.periodic_x), sz = span(fz, nz, g.periodic_z);
  const int i = sx.lo, i1 = sx.hi, k = sz.lo, k1 = sz.hi;
  const double tx = sx.t, tz = sz.t;
  const double a = field[g.node(s, i, k)], b = field[g.node(s, i1, k)], c = field[g.node(s, i, k1)],
               d = field[g.node(s, i1, k1)];
  return (1.0 - tz) * ((1.0 - tx) * a + tx * b) + tz * ((1.0 - tx) * c + tx * d);
}

}  // namespace gs::mesh
