#include "fixes/particle_shifting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/pair_sweep.hpp"

namespace gs {

namespace {

// First sweep: C_a (less a's own term), grad C_a, the gradients of the fields carried by the shift,
// the wall part of grad C_a, sum_w V_w grad_a W_aw, which points from a towards the walls it sees, and
// the squared distance from a to its nearest wall particle.
struct ConcentrationGroup {
  static constexpr bool needs_W = true;
  const ParticleSet& ps;
  const double* volume;
  double *c, *cx, *cz, *ux, *uz, *wx, *wz, *px, *pz, *rx, *rz, *tx, *tz, *wall_r2;
  struct Acc {
    double u, w, p, rho, v;
    bool wall;
    double c = 0, cx = 0, cz = 0, ux = 0, uz = 0, wx = 0, wz = 0, px = 0, pz = 0, rx = 0, rz = 0, tx = 0, tz = 0;
    double wall_r2 = std::numeric_limits<double>::infinity();
  };
  [[nodiscard]] Acc begin(std::uint32_t a) const {
    return {ps.u[a], ps.w[a], ps.p[a], ps.rho[a], volume[a], ps.kind[a] == Kind::Wall};
  }
  void interact(Acc& A, const Pair& pr) {
    const std::uint32_t b = pr.b;
    const double vb = volume[b], gx = pr.F * pr.dx, gz = pr.F * pr.dz;  // grad_a W_ab = -grad_b W_ba
    if (ps.kind[b] == Kind::Wall) {
      A.tx += vb * gx;
      A.tz += vb * gz;
      A.wall_r2 = std::min(A.wall_r2, pr.r2);
    }
    if (A.wall) {
      tx[b] -= A.v * gx;
      tz[b] -= A.v * gz;
      wall_r2[b] = std::min(wall_r2[b], pr.r2);
    }
    const double du = ps.u[b] - A.u, dw = ps.w[b] - A.w, dp = ps.p[b] - A.p, dr = ps.rho[b] - A.rho;
    A.c += vb * pr.W;
    A.cx += vb * gx;
    A.cz += vb * gz;
    A.ux += vb * du * gx;
    A.uz += vb * du * gz;
    A.wx += vb * dw * gx;
    A.wz += vb * dw * gz;
    A.px += vb * dp * gx;
    A.pz += vb * dp * gz;
    A.rx += vb * dr * gx;
    A.rz += vb * dr * gz;
    // b: V_a (f_a - f_b) grad_b W_ba = V_a (f_b - f_a) grad_a W_ab.
    const double va = A.v;
    c[b] += va * pr.W;
    cx[b] -= va * gx;
    cz[b] -= va * gz;
    ux[b] += va * du * gx;
    uz[b] += va * du * gz;
    wx[b] += va * dw * gx;
    wz[b] += va * dw * gz;
    px[b] += va * dp * gx;
    pz[b] += va * dp * gz;
    rx[b] += va * dr * gx;
    rz[b] += va * dr * gz;
  }
  void finish(std::uint32_t a, const Acc& A) {
    c[a] += A.c;
    cx[a] += A.cx;
    cz[a] += A.cz;
    ux[a] += A.ux;
    uz[a] += A.uz;
    wx[a] += A.wx;
    wz[a] += A.wz;
    px[a] += A.px;
    pz[a] += A.pz;
    rx[a] += A.rx;
    rz[a] += A.rz;
    tx[a] += A.tx;
    tz[a] += A.tz;
    wall_r2[a] = std::min(wall_r2[a], A.wall_r2);
  }
};

// Second sweep: the free-surface normal as the kernel average of grad C over the neighbours (the
// disorder in one particle's grad C averages out; the truncation at the surface does not), and
// whether a particle lies within one support of a free-surface particle.
struct SurfaceGroup {
  static constexpr bool needs_W = true;
  const double *volume, *cx, *cz;
  const char* surface;
  double *nx, *nz;
  char* near;
  struct Acc {
    double v, cx, cz;
    bool surface;
    double nx = 0, nz = 0;
    bool near = false;
  };
  [[nodiscard]] Acc begin(std::uint32_t a) const { return {volume[a], cx[a], cz[a], surface[a] != 0}; }
  void interact(Acc& A, const Pair& pr) {
    const std::uint32_t b = pr.b;
    A.nx += volume[b] * cx[b] * pr.W;
    A.nz += volume[b] * cz[b] * pr.W;
    A.near = A.near || surface[b];
    nx[b] += A.v * A.cx * pr.W;
    nz[b] += A.v * A.cz * pr.W;
    if (A.surface) near[b] = 1;
  }
  void finish(std::uint32_t a, const Acc& A) {
    nx[a] += A.nx;
    nz[a] += A.nz;
    if (A.near || A.surface) near[a] = 1;
  }
};

}  // namespace

void ParticleShifting::resize(std::size_t n) {
  for (auto* v : {&c_, &cx_, &cz_, &ux_, &uz_, &wx_, &wz_, &px_, &pz_, &rx_, &rz_, &tx_, &tz_, &nx_, &nz_, &volume_}) {
    if (n > v->capacity()) v->reserve(n + n / 16);
    v->assign(n, 0.0);
  }
  if (n > wall_r2_.capacity()) wall_r2_.reserve(n + n / 16);
  wall_r2_.assign(n, std::numeric_limits<double>::infinity());
  for (auto* v : {&surface_, &near_surface_}) {
    if (n > v->capacity()) v->reserve(n + n / 16);
    v->assign(n, 0);
  }
}

void ParticleShifting::setup(SimState& state) { last_time_ = state.time; }

void ParticleShifting::end_of_step(SimState& state) {
  const double dt = state.time - last_time_;
  last_time_ = state.time;
  auto& ps = state.particles;
  const std::size_t n = ps.size();
  resize(n);
  double umax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : umax2)
  for (std::size_t i = 0; i < n; ++i) {
    volume_[i] = ps.m[i] / (ps.rho[i] * ps.phi[i]);
    if (ps.kind[i] == Kind::Fluid) umax2 = std::max(umax2, ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
  }
  const double h = state.discretisation.h, D = spec_.coefficient * h * std::sqrt(umax2) * dt;
  if (!(D > 0.0)) return;

  ConcentrationGroup conc{ps,         volume_.data(), c_.data(),  cx_.data(),     cz_.data(), ux_.data(),
                          uz_.data(), wx_.data(),     wz_.data(), px_.data(),     pz_.data(), rx_.data(),
                          rz_.data(), tx_.data(),     tz_.data(), wall_r2_.data()};
  sweep_pairs(state, conc);
  // a's own term of C_a, with its own smoothing length where it varies (porous media).
  const auto& scale = state.neighbours.smoothing_scale();
  std::size_t surface_count = 0;
  with_kernel(state.discretisation.kernel, h, [&](const auto& kernel) {
    using K = std::decay_t<decltype(kernel)>;
#pragma omp parallel for schedule(static) reduction(+ : surface_count)
    for (std::size_t i = 0; i < n; ++i) {
      const double w0 = scale.empty() ? kernel.W(0.0) : K(h * scale[i]).W(0.0);
      c_[i] += volume_[i] * w0;
      const bool s = ps.kind[i] == Kind::Fluid && c_[i] < spec_.surface_concentration;
      surface_[i] = s;
      surface_count += s;
    }
  });
  surface_count_ = surface_count;

  if (surface_count > 0) {
    SurfaceGroup surf{volume_.data(), cx_.data(), cz_.data(),          surface_.data(),
                      nx_.data(),     nz_.data(), near_surface_.data()};
    sweep_pairs(state, surf);
  }

  // The shift, capped, and the fields carried along to first order.
  const bool optimised = spec_.type == ShiftingType::Optimised;
  const double cap = spec_.max_shift * state.discretisation.l0;
  const double wall_guard = spec_.wall_distance * state.discretisation.l0, wall_guard2 = wall_guard * wall_guard;
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::Fluid) continue;
    double gx = cx_[i], gz = cz_[i];
    if (optimised ? near_surface_[i] : surface_[i]) {
      const double len = std::hypot(nx_[i], nz_[i]);
      if (len > 0.0) {  // drop the part along the surface normal
        const double ex = nx_[i] / len, ez = nz_[i] / len, along = gx * ex + gz * ez;
        gx -= along * ex;
        gz -= along * ez;
      }
    }
    double dx = -D * gx, dz = -D * gz;
    if (wall_r2_[i] < wall_guard2) {  // near a wall: drop the part of the shift towards it
      const double len = std::hypot(tx_[i], tz_[i]);
      if (const double towards = len > 0.0 ? (dx * tx_[i] + dz * tz_[i]) / len : 0.0; towards > 0.0) {
        dx -= towards * tx_[i] / len;
        dz -= towards * tz_[i] / len;
      }
    }
    const double d2 = dx * dx + dz * dz;
    if (d2 > cap * cap) {
      const double f = cap / std::sqrt(d2);
      dx *= f;
      dz *= f;
    }
    ps.u[i] += dx * ux_[i] + dz * uz_[i];
    ps.w[i] += dx * wx_[i] + dz * wz_[i];
    ps.p[i] += dx * px_[i] + dz * pz_[i];
    ps.rho[i] += dx * rx_[i] + dz * rz_[i];
    ps.x[i] = state.domain.wrap_x(ps.x[i] + dx);
    ps.z[i] = state.domain.wrap_z(ps.z[i] + dz);
    moved2 = std::max(moved2, dx * dx + dz * dz);
  }
  state.neighbours.add_displacement_within_step(std::sqrt(moved2));
}

void ParticleShifting::save(io::CheckpointWriter& w) const { w.real("last_time", last_time_); }

void ParticleShifting::load(const io::CheckpointReader& r) { last_time_ = r.real("last_time"); }

}  // namespace gs
