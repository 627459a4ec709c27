#include "isph/particle_ppe.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "equations/pair_loop.hpp"

namespace gs::isph {

namespace {

// d^2 W / dr^2 of the two kernels (kernel/kernel.hpp), for lap W = W'' + W'/r in 2D.
double second_derivative(const CubicSpline& k, double r) {
  const double q = r * k.inv_h;
  if (q < 1.0) return k.sigma_h2 * (-3.0 + 4.5 * q);
  if (q < 2.0) return k.sigma_h2 * 1.5 * (2.0 - q);
  return 0.0;
}
double second_derivative(const WendlandC2& k, double r) {
  const double q = r * k.inv_h;
  if (q >= 2.0) return 0.0;
  const double t = 1.0 - 0.5 * q;
  return -5.0 * k.sigma_h2 * t * t * (1.0 - 2.0 * q);
}

// The Laplacian's pair weight k_ab (lap p_a = sum_b V_b k_ab (p_b - p_a)), with the pair's smoothing
// length h (s_a + s_b) / 2 where the particles carry smoothing scales s (a porous bed).
template <class Kernel>
struct LaplacianWeight {
  Kernel kernel;
  bool higher_order;
  double eta2;
  const double* scale = nullptr;
  [[nodiscard]] double operator()(const Pair& pr) const {
    return at_scale(scale ? 0.5 * (scale[pr.a] + scale[pr.b]) : 1.0, pr);
  }
  // With the pair's smoothing scale s_ab given (an imaginary neighbour).
  [[nodiscard]] double at_scale(double sab, const Pair& pr) const {
    if (higher_order) {
      if (!scale) return 0.5 * (second_derivative(kernel, std::sqrt(pr.r2)) - pr.F);
      return 0.5 * (second_derivative(Kernel(kernel.h * sab, kernel.inv_h / sab), std::sqrt(pr.r2)) - pr.F);
    }
    return -2.0 * pr.F * pr.r2 / (pr.r2 + eta2 * sab * sab);
  }
};

// The imaginary particles of the outflow wall (Section 4.2) within reach of fluid particle a, as a
// Dirichlet boundary: fn(pr, P_o, s_ab) with pr.a = pr.b = a, r_ab = r_a - r_o, and F and W of the
// pair's kernel (the mean of a's smoothing scale and the imaginary particles' 1). Their volume is l0^2.
template <class Kernel, class Fn>
void for_each_imaginary_neighbour(const ImaginaryLattice& wall, const SimState& s, const Kernel& kernel,
                                  const double* scale, std::uint32_t a, Fn&& fn) {
  const double sab = scale ? 0.5 * (scale[a] + 1.0) : 1.0;
  const Kernel k = scale ? Kernel(kernel.h * sab, kernel.inv_h / sab) : kernel;
  const double x = s.particles.x[a], z = s.particles.z[a];
  if (wall.x_line - x >= k.support()) return;
  const double rho_g = s.fluid.rho0 * std::abs(s.fluid.gz);
  wall.for_each(x, z, k.support(), [&](double dx, double dz, double z_o) {
    const double r2 = dx * dx + dz * dz, r = std::sqrt(r2);
    fn(Pair{a, a, dx, dz, r2, k.F(r), k.W(r)}, wall.pressure(rho_g, z_o), sab);
  });
}

// The same for every fluid particle i: fn(i, pr, P_o, s_ab, V_o) (nothing without an imaginary wall).
// Each call writes to particle i only, so the loop runs in parallel.
template <class Kernel, class Fn>
void for_each_imaginary_pair(const std::optional<ImaginaryLattice>& wall, const SimState& s, const Kernel& kernel,
                             const double* scale, Fn&& fn) {
  if (!wall) return;
  const double vo = wall->volume();
  const std::size_t n = s.particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.particles.kind[i] != Kind::Fluid) continue;
    for_each_imaginary_neighbour(*wall, s, kernel, scale, static_cast<std::uint32_t>(i),
                                 [&](const Pair& pr, double p_o, double sab) { fn(i, pr, p_o, sab, vo); });
  }
}

// Sweep 1: position divergence, kernel density, correction matrix, the gradient of the predicted
// velocity u* and of the drag factor k = 1 / (1 + dt K), the wall rows' weights, and the number of
// matrix entries of every row. A wall shows a fluid neighbour a the velocity k_a u*_w of a wall at rest
// (u*_w = dt g), so that it adds nothing to a's divergence in still water; an inflow dummy, which its
// hydrostatic pressure holds up as well, shows its prescribed velocity plus k_a dt g.
struct Geometry {
  static constexpr bool needs_W = true;
  const ParticleSet& ps;
  const double *us, *ws;
  const double *vol, *k;  // k null: no drag (clear water)
  double rho0, gx, gz, dt;
  double *div_r, *rho_hat, *m, *g, *gc, *wsum, *wrhs;
  int* count;
  struct Acc {
    double divr = 0, rhohat = 0, mxx = 0, mxz = 0, mzz = 0, gxx = 0, gxz = 0, gzx = 0, gzz = 0, gcx = 0, gcz = 0,
           wsum = 0, wrhs = 0;
    int count = 0;
  };
  Acc begin(std::uint32_t) const { return {}; }
  void interact(Acc& acc, const Pair& pr) {
    const std::uint32_t a = pr.a, b = pr.b;
    const bool fa = ps.kind[a] == Kind::Fluid, fb = ps.kind[b] == Kind::Fluid;
    if (!fa && !fb) return;
    const double va = vol[a], vb = vol[b];
    const double F = pr.F, dx = pr.dx, dz = pr.dz;
    const double fr2 = -F * pr.r2;
    acc.divr += vb * fr2;
    div_r[b] += va * fr2;
    acc.rhohat += rho0 * vb * pr.W;
    rho_hat[b] += rho0 * va * pr.W;
    const double mxx = -F * dx * dx, mxz = -F * dx * dz, mzz = -F * dz * dz;
    acc.mxx += vb * mxx;
    acc.mxz += vb * mxz;
    acc.mzz += vb * mzz;
    m[3 * b] += va * mxx;
    m[3 * b + 1] += va * mxz;
    m[3 * b + 2] += va * mzz;
    // A wall at rest or a dummy, seen from the fluid side (1 * u is exact, so clear water keeps its sums).
    const double du = F * (seen(us, gx, b, a, fb) - seen(us, gx, a, b, fa)),
                 dw = F * (seen(ws, gz, b, a, fb) - seen(ws, gz, a, b, fa));
    if (k && fa && fb) {
      const double dc = F * (k[b] - k[a]);
      acc.gcx += vb * dc * dx;
      acc.gcz += vb * dc * dz;
      gc[2 * b] += va * dc * dx;
      gc[2 * b + 1] += va * dc * dz;
    }
    acc.gxx += vb * du * dx;
    acc.gxz += vb * du * dz;
    acc.gzx += vb * dw * dx;
    acc.gzz += vb * dw * dz;
    g[4 * b] += va * du * dx;
    g[4 * b + 1] += va * du * dz;
    g[4 * b + 2] += va * dw * dx;
    g[4 * b + 3] += va * dw * dz;
    const double rg = rho0 * (gx * dx + gz * dz) * pr.W;  // rho0 W g . (r_a - r_b)
    if (!fa) {
      acc.wsum += pr.W;
      acc.wrhs += rg;
    }
    if (!fb) {
      wsum[b] += pr.W;
      wrhs[b] -= rg;
    }
    ++acc.count;
    ++count[b];
  }
  void finish(std::uint32_t a, const Acc& acc) {
    div_r[a] += acc.divr;
    rho_hat[a] += acc.rhohat;
    m[3 * a] += acc.mxx;
    m[3 * a + 1] += acc.mxz;
    m[3 * a + 2] += acc.mzz;
    g[4 * a] += acc.gxx;
    g[4 * a + 1] += acc.gxz;
    g[4 * a + 2] += acc.gzx;
    g[4 * a + 3] += acc.gzz;
    if (k) {
      gc[2 * a] += acc.gcx;
      gc[2 * a + 1] += acc.gcz;
    }
    wsum[a] += acc.wsum;
    wrhs[a] += acc.wrhs;
    count[a] += acc.count;
  }
  // One component (v, with gravity's g) of the predicted velocity of particle j as fluid particle i sees it.
  [[nodiscard]] double seen(const double* v, double g, std::uint32_t j, std::uint32_t i, bool fluid_j) const {
    if (fluid_j) return v[j];
    const double ki = k ? k[i] : 1.0;
    return ps.kind[j] == Kind::Inflow ? v[j] + ki * dt * g : ki * v[j];
  }
};

// The Laplacian's first moment e_a = sum_b V_b k_ab r_ba, its error for a linear field (grad p . e_a).
template <class Kernel>
struct LaplacianMoment {
  static constexpr bool needs_W = false;
  const ParticleSet& ps;
  LaplacianWeight<Kernel> weight;
  const double* vol;
  double* e;
  struct Acc {
    double x = 0, z = 0;
  };
  Acc begin(std::uint32_t) const { return {}; }
  void interact(Acc& acc, const Pair& pr) {
    const std::uint32_t a = pr.a, b = pr.b;
    if (ps.kind[a] != Kind::Fluid && ps.kind[b] != Kind::Fluid) return;
    const double k = weight(pr);
    const double vb = vol[b] * k, va = vol[a] * k;
    acc.x -= vb * pr.dx;
    acc.z -= vb * pr.dz;
    e[2 * b] += va * pr.dx;
    e[2 * b + 1] += va * pr.dz;
  }
  void finish(std::uint32_t a, const Acc& acc) {
    e[2 * a] += acc.x;
    e[2 * a + 1] += acc.z;
  }
};

// The coefficient of div(c grad p) at fluid particle i, c = phi k with the drag factor k = 1 / (1 + dt K)
// (k null: clear water, c = 1).
struct Coefficient {
  const double* phi = nullptr;
  const double* k = nullptr;
  const double* gc = nullptr;  // grad c per particle (x, z), in the divergence's gradient form
  [[nodiscard]] double at(std::uint32_t i) const { return phi[i] * k[i]; }
  // The plain pair weight's coefficient: the harmonic mean of the two, or the fluid's own beside a wall.
  [[nodiscard]] double mean(std::uint32_t a, std::uint32_t b, bool fa, bool fb) const {
    if (!k) return 1.0;
    if (!fa) return at(b);
    if (!fb) return at(a);
    return 2.0 * at(a) * at(b) / (at(a) + at(b));
  }
};

// The pair weight with the linear correction, V_b (c_i (k_ab - e_i . L_i grad_i W_ab) + grad c_i . L_i
// grad_i W_ab): exact for div(c grad p) = c lap p + grad c . grad p of a linear p. Without the
// correction (e_all null): V_b c_ib k_ab. sign = +1 for a's row, -1 for b's (grad_b W_ba = -grad_a W_ab).
inline double corrected_weight(double v, double k, const double* e_all, const double* L_all, const Coefficient& cf,
                               std::uint32_t i, std::uint32_t j, bool fi, bool fj, const Pair& pr, double sign) {
  if (!e_all) return v * cf.mean(i, j, fi, fj) * k;
  const double* e = e_all + 2 * i;
  const double* L = L_all + 4 * i;
  const double gx = sign * pr.F * pr.dx, gz = sign * pr.F * pr.dz;
  const double lx = L[0] * gx + L[1] * gz, lz = L[2] * gx + L[3] * gz;
  if (!cf.k) return v * (k - (e[0] * lx + e[1] * lz));
  const double* gc = cf.gc + 2 * i;
  return v * (cf.at(i) * (k - (e[0] * lx + e[1] * lz)) + gc[0] * lx + gc[1] * lz);
}

// Sweep 2: the matrix entries, into each row's slots. An inflow dummy is a neighbour of known pressure
// (its hydrostatic one): its weight times p goes to the row's right-hand side.
template <class Kernel>
struct Matrix {
  static constexpr bool needs_W = true;
  const ParticleSet& ps;
  LaplacianWeight<Kernel> weight;
  const double* vol;
  Coefficient cf;
  const int* unknown;
  const unsigned char* surface;
  const double* wsum;
  double* diag;
  double* diag_plain;  // without the linear correction
  unsigned char* near_surface;
  int* cursor;
  int* slot_column;
  double* slot_value;
  double* slot_plain;
  const double* e;  // the Laplacian's first moments (null: no linear correction)
  const double* L;  // the correction matrices
  const double* p;  // the pressure of the dummies
  double *known, *known_plain;
  unsigned char* held;  // the row has a neighbour of known pressure
  struct Acc {
    double diag = 0, plain = 0, known = 0, known_plain = 0;
    unsigned char near = 0, held = 0;
  };
  Acc begin(std::uint32_t) const { return {}; }
  void put(std::uint32_t row, std::uint32_t col, double v, double plain) {
    const int k = cursor[row]++;
    slot_column[k] = static_cast<int>(col);
    slot_value[k] = v;
    slot_plain[k] = plain;
  }
  void interact(Acc& acc, const Pair& pr) {
    const std::uint32_t a = pr.a, b = pr.b;
    const bool fa = ps.kind[a] == Kind::Fluid, fb = ps.kind[b] == Kind::Fluid;
    if (!fa && !fb) return;
    if (surface[a]) near_surface[b] = 1;
    if (surface[b]) acc.near = 1;
    const bool ua = unknown[a] >= 0, ub = unknown[b] >= 0;
    if (!ua && !ub) return;
    const double kappa = (fa || fb) ? weight(pr) : 0.0;
    if (ua) {
      if (fa) {
        const double k0 = vol[b] * cf.mean(a, b, fa, fb) * kappa,
                     k = corrected_weight(vol[b], kappa, e, L, cf, a, b, fa, fb, pr, 1.0);
        acc.diag += k;
        acc.plain += k0;
        if (ub) {
          put(a, b, -k, -k0);
        } else if (ps.kind[b] == Kind::Inflow) {
          acc.known += k * p[b];
          acc.known_plain += k0 * p[b];
          acc.held = 1;
        }
      } else if (ub) {
        put(a, b, -pr.W / wsum[a], -pr.W / wsum[a]);
      }
    }
    if (ub) {
      if (fb) {
        const double k0 = vol[a] * cf.mean(b, a, fb, fa) * kappa,
                     k = corrected_weight(vol[a], kappa, e, L, cf, b, a, fb, fa, pr, -1.0);
        diag[b] += k;
        diag_plain[b] += k0;
        if (ua) {
          put(b, a, -k, -k0);
        } else if (ps.kind[a] == Kind::Inflow) {
          known[b] += k * p[a];
          known_plain[b] += k0 * p[a];
          held[b] = 1;
        }
      } else if (ua) {
        put(b, a, -pr.W / wsum[b], -pr.W / wsum[b]);
      }
    }
  }
  void finish(std::uint32_t a, const Acc& acc) {
    diag[a] += acc.diag;
    diag_plain[a] += acc.plain;
    known[a] += acc.known;
    known_plain[a] += acc.known_plain;
    near_surface[a] |= acc.near;
    held[a] |= acc.held;
  }
};

// The pressure gradient at fluid particles, sum_b V_b (p_b - p_a) grad_a W_ab (before the correction
// matrix); the pair term has the same sign for b.
struct Gradient {
  static constexpr bool needs_W = false;
  const ParticleSet& ps;
  const double* p;
  const double* vol;
  double *gx, *gz;
  struct Acc {
    double x = 0, z = 0;
  };
  Acc begin(std::uint32_t) const { return {}; }
  void interact(Acc& acc, const Pair& pr) {
    const std::uint32_t a = pr.a, b = pr.b;
    const bool fa = ps.kind[a] == Kind::Fluid, fb = ps.kind[b] == Kind::Fluid;
    if (!fa && !fb) return;
    const double s = (p[b] - p[a]) * pr.F;
    if (fa) {
      acc.x += vol[b] * s * pr.dx;
      acc.z += vol[b] * s * pr.dz;
    }
    if (fb) {
      gx[b] += vol[a] * s * pr.dx;
      gz[b] += vol[a] * s * pr.dz;
    }
  }
  void finish(std::uint32_t a, const Acc& acc) {
    gx[a] += acc.x;
    gz[a] += acc.z;
  }
};

template <class Kernel>
struct LaplacianOf {
  static constexpr bool needs_W = false;
  const ParticleSet& ps;
  LaplacianWeight<Kernel> weight;
  const double* f;
  const double* vol;
  double* out;
  const double* e;
  const double* L;
  struct Acc {
    double s = 0;
  };
  Acc begin(std::uint32_t) const { return {}; }
  void interact(Acc& acc, const Pair& pr) {
    const std::uint32_t a = pr.a, b = pr.b;
    const bool fa = ps.kind[a] == Kind::Fluid, fb = ps.kind[b] == Kind::Fluid;
    if (!fa && !fb) return;
    const double k = weight(pr), df = f[b] - f[a];
    if (fa) acc.s += corrected_weight(vol[b], k, e, L, {}, a, b, fa, fb, pr, 1.0) * df;
    if (fb) out[b] -= corrected_weight(vol[a], k, e, L, {}, b, a, fb, fa, pr, -1.0) * df;
  }
  void finish(std::uint32_t a, const Acc& acc) { out[a] += acc.s; }
};

// The wall's kernel sum c_a = sum_w V_w W_aw at fluid particles, and its outward direction
// n_a = -sum_w V_w grad_a W_aw (away from the walls).
struct WallProximity {
  static constexpr bool needs_W = true;
  const ParticleSet& ps;
  double inv_rho0;
  double *c, *nx, *nz;
  struct Acc {
    double c = 0, x = 0, z = 0;
  };
  Acc begin(std::uint32_t) const { return {}; }
  void interact(Acc& acc, const Pair& pr) {
    const Kind ka = ps.kind[pr.a], kb = ps.kind[pr.b];
    if (ka == Kind::Fluid && kb == Kind::Wall) {
      const double v = ps.m[pr.b] * inv_rho0;
      acc.c += v * pr.W;
      acc.x -= v * pr.F * pr.dx;
      acc.z -= v * pr.F * pr.dz;
    } else if (kb == Kind::Fluid && ka == Kind::Wall) {
      const double v = ps.m[pr.a] * inv_rho0;
      c[pr.b] += v * pr.W;
      nx[pr.b] += v * pr.F * pr.dx;  // grad_b W_ba = -F r_ab
      nz[pr.b] += v * pr.F * pr.dz;
    }
  }
  void finish(std::uint32_t a, const Acc& acc) {
    c[a] += acc.c;
    nx[a] += acc.x;
    nz[a] += acc.z;
  }
};

// The particles' smoothing scales (null: one smoothing length).
const double* scale_of(const SimState& s) {
  const auto& scale = s.neighbours.smoothing_scale();
  return scale.empty() ? nullptr : scale.data();
}

template <class V>
void zero(V& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 16);
  v.assign(n, typename V::value_type{});
}

}  // namespace

const SparseSystem& ParticlePpe::assemble(const SimState& s, std::span<const double> us, std::span<const double> ws,
                                          std::span<const double> drag, double dt, const ImaginaryLattice* wall) {
  const ParticleSet& ps = s.particles;
  const std::size_t n = ps.size();
  const double rho0 = s.fluid.rho0, inv_rho0 = 1.0 / rho0, h = s.discretisation.h, l0 = s.discretisation.l0;
  // Bulk volumes m / (rho0 phi) (walls m / rho0); in a porous medium the drag factor k = 1 / (1 + dt K).
  porous_ = s.porous.has_value();
  outflow_ = wall ? std::optional<ImaginaryLattice>(*wall) : std::nullopt;
  zero(vol_, n);
  zero(k_, porous_ ? n : 0);
  zero(gc_, porous_ ? 2 * n : 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const bool fluid = ps.kind[i] == Kind::Fluid;
    vol_[i] = fluid_like(ps.kind[i]) ? ps.m[i] * inv_rho0 / ps.phi[i] : ps.m[i] * inv_rho0;
    if (porous_ && fluid) k_[i] = 1.0 / (1.0 + dt * (drag.empty() ? 0.0 : drag[i]));
  }
  const double* drag_factor = porous_ ? k_.data() : nullptr;
  if (rho_hat0_h_ != h) {  // the kernel density of a full square lattice of spacing l0
    rho_hat0_ = 0.0;
    with_kernel(s.discretisation.kernel, h, [&](const auto& k) {
      const int reach = static_cast<int>(std::ceil(k.support() / l0)) + 1;
      for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j) rho_hat0_ += rho0 * l0 * l0 * k.W(l0 * std::hypot(i, j));
    });
    rho_hat0_h_ = h;
  }
  for (auto* v : {&div_r_, &rho_hat_, &wsum_, &wrhs_, &div_u_, &diag_}) zero(*v, n);
  zero(m_, 3 * n);
  zero(g_, 4 * n);
  zero(inv_, 4 * n);
  zero(count_, n);
  zero(surface_, n);
  zero(near_surface_, n);

  // 1. Geometry and the divergence's parts.
  {
    Geometry geo{ps,         us.data(),  ws.data(),    vol_.data(),   drag_factor,     rho0,
                 s.fluid.gx, s.fluid.gz, dt,           div_r_.data(), rho_hat_.data(), m_.data(),
                 g_.data(),  gc_.data(), wsum_.data(), wrhs_.data(),  count_.data()};
    with_kernel(s.discretisation.kernel, h, [&](const auto& k) { for_each_pair(s.neighbours, ps, s.domain, k, geo); });
  }
  const double w0 = with_kernel(s.discretisation.kernel, h, [](const auto& k) { return k.W(0.0); });
  const double* scale = scale_of(s);
  // The imaginary wall's particles in the kernel sums; their velocity is a's (zero gradient).
  with_kernel(s.discretisation.kernel, h, [&](const auto& k) {
    for_each_imaginary_pair(outflow_, s, k, scale, [&](std::size_t i, const Pair& pr, double, double, double vo) {
      div_r_[i] -= vo * pr.F * pr.r2;
      rho_hat_[i] += rho0 * vo * pr.W;
      m_[3 * i] -= vo * pr.F * pr.dx * pr.dx;
      m_[3 * i + 1] -= vo * pr.F * pr.dx * pr.dz;
      m_[3 * i + 2] -= vo * pr.F * pr.dz * pr.dz;
    });
  });
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    rho_hat_[i] += scale ? rho0 * vol_[i] * w0 / (scale[i] * scale[i]) : ps.m[i] * w0;
    const bool fluid = ps.kind[i] == Kind::Fluid;
    const CorrectionMatrix c =
        (fluid ? invert_moments(m_[3 * i], m_[3 * i + 1], m_[3 * i + 2], opt_.min_determinant) : std::nullopt)
            .value_or(CorrectionMatrix{1.0, 0.0, 1.0});
    double* L = &inv_[4 * i];
    L[0] = c.xx;
    L[1] = L[2] = c.xz;
    L[3] = c.zz;
    const double* G = &g_[4 * i];
    div_u_[i] = opt_.higher_order_source ? L[0] * G[0] + L[1] * G[1] + L[2] * G[2] + L[3] * G[3] : G[0] + G[3];
    surface_[i] = fluid && div_r_[i] < opt_.surface_threshold;
    if (porous_ && fluid) {
      // div(phi u*) = phi div u* + u* . grad phi, and grad c = phi grad k + k grad phi, each with the
      // divergence's gradient form and the profile's grad phi: a flow along the layers sees no
      // porosity gradient however its particles are arranged.
      const auto gp = s.porous->porosity_gradient(ps.x[i], ps.z[i]);
      div_u_[i] = ps.phi[i] * div_u_[i] + us[i] * gp[0] + ws[i] * gp[1];
      double* gc = &gc_[2 * i];
      double x = gc[0], z = gc[1];
      if (opt_.higher_order_source) {
        x = L[0] * gc[0] + L[1] * gc[1];
        z = L[2] * gc[0] + L[3] * gc[1];
      }
      gc[0] = ps.phi[i] * x + k_[i] * gp[0];
      gc[1] = ps.phi[i] * z + k_[i] * gp[1];
    }
  }

  zero(e_, 2 * n);
  if (opt_.linear_laplacian) {
    with_kernel(s.discretisation.kernel, h, [&](const auto& k) {
      using K = std::decay_t<decltype(k)>;
      LaplacianMoment<K> mom{ps, {k, opt_.higher_order_laplacian, 0.01 * h * h, scale}, vol_.data(), e_.data()};
      for_each_pair(s.neighbours, ps, s.domain, k, mom);
      for_each_imaginary_pair(outflow_, s, k, scale, [&](std::size_t i, const Pair& pr, double, double sab, double vo) {
        const double w = vo * mom.weight.at_scale(sab, pr);
        e_[2 * i] -= w * pr.dx;
        e_[2 * i + 1] -= w * pr.dz;
      });
    });
  }
  dt_ = dt;
  return build(s);
}

const SparseSystem& ParticlePpe::build(const SimState& s) {
  const ParticleSet& ps = s.particles;
  const std::size_t n = ps.size();
  const double rho0 = s.fluid.rho0, h = s.discretisation.h, dt = dt_;
  // 2. Unknowns and row slots.
  unknown_.assign(n, -1);
  rows_.clear();
  surface_count_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool fluid = ps.kind[i] == Kind::Fluid;
    if (fluid && surface_[i]) ++surface_count_;
    if ((fluid && !surface_[i]) || (ps.kind[i] == Kind::Wall && wsum_[i] > 0.0)) {
      unknown_[i] = static_cast<int>(rows_.size());
      rows_.push_back(static_cast<int>(i));
    }
  }
  std::fill(diag_.begin(), diag_.end(), 0.0);
  zero(diag_plain_, n);
  zero(known_, n);
  zero(known_plain_, n);
  zero(held_, n);
  std::fill(near_surface_.begin(), near_surface_.end(), 0);
  slot_begin_.assign(n + 1, 0);
  cursor_.assign(n, 0);
  int total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    slot_begin_[i] = total;
    cursor_[i] = total + 1;  // slot 0 of a row: its diagonal
    if (unknown_[i] >= 0) total += count_[i] + 1;
  }
  slot_begin_[n] = total;
  if (static_cast<std::size_t>(total) > slot_column_.capacity()) {
    slot_column_.reserve(total + total / 8);
    slot_value_.reserve(total + total / 8);
  }
  slot_column_.resize(total);
  slot_value_.resize(total);
  if (static_cast<std::size_t>(total) > slot_plain_.capacity()) slot_plain_.reserve(total + total / 8);
  slot_plain_.resize(total);

  // 3. The matrix entries.
  with_kernel(s.discretisation.kernel, h, [&](const auto& k) {
    using K = std::decay_t<decltype(k)>;
    Matrix<K> mat{ps,
                  {k, opt_.higher_order_laplacian, 0.01 * h * h, scale_of(s)},
                  vol_.data(),
                  {ps.phi.data(), porous_ ? k_.data() : nullptr, gc_.data()},
                  unknown_.data(),
                  surface_.data(),
                  wsum_.data(),
                  diag_.data(),
                  diag_plain_.data(),
                  near_surface_.data(),
                  cursor_.data(),
                  slot_column_.data(),
                  slot_value_.data(),
                  slot_plain_.data(),
                  opt_.linear_laplacian ? e_.data() : nullptr,
                  inv_.data(),
                  ps.p.data(),
                  known_.data(),
                  known_plain_.data(),
                  held_.data()};
    for_each_pair(s.neighbours, ps, s.domain, k, mat);
    // The imaginary wall: neighbours of known pressure P_o.
    for_each_imaginary_pair(
        outflow_, s, k, scale_of(s), [&](std::size_t i, const Pair& pr, double p_o, double sab, double vo) {
          if (unknown_[i] < 0) return;
          const auto a = static_cast<std::uint32_t>(i);
          const double kappa = mat.weight.at_scale(sab, pr);
          const double k0 = vo * mat.cf.mean(a, a, true, false) * kappa,
                       kc = corrected_weight(vo, kappa, mat.e, mat.L, mat.cf, a, a, true, false, pr, 1.0);
          diag_[i] += kc;
          diag_plain_[i] += k0;
          known_[i] += kc * p_o;
          known_plain_[i] += k0 * p_o;
          held_[i] = 1;
        });
  });

  // 4. Compressed rows, columns ascending; the right-hand side.
  SparseSystem& sys = system_;
  sys.n = static_cast<int>(rows_.size());
  sys.row_begin.resize(rows_.size() + 1);
  sys.rhs.resize(rows_.size());
  sys.column.clear();
  sys.value.clear();
  plain_rows_ = 0;
  if (static_cast<std::size_t>(total) > sys.column.capacity()) {
    sys.column.reserve(total + total / 8);
    sys.value.reserve(total + total / 8);
  }
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const auto i = static_cast<std::size_t>(rows_[r]);
    const bool fluid = ps.kind[i] == Kind::Fluid;
    sys.row_begin[r] = static_cast<int>(sys.column.size());
    const std::size_t first = sys.column.size();
    // The linear correction where it keeps the row diagonally strong; the plain weights where the
    // support is too thin for it (its diagonal would fall below half the plain one, or vanish).
    const bool plain = fluid && opt_.linear_laplacian && !(diag_[i] >= 0.5 * diag_plain_[i]);
    if (plain) ++plain_rows_;
    const std::vector<double>& values = plain ? slot_plain_ : slot_value_;
    sys.column.push_back(static_cast<int>(r));
    sys.value.push_back(fluid ? (plain ? diag_plain_[i] : diag_[i]) : 1.0);
    for (int k = slot_begin_[i] + 1; k < cursor_[i]; ++k) {
      sys.column.push_back(unknown_[slot_column_[k]]);
      sys.value.push_back(values[k]);
    }
    for (std::size_t a = first + 1; a < sys.column.size(); ++a)  // insertion sort of the short row
      for (std::size_t b = a; b > first && sys.column[b - 1] > sys.column[b]; --b) {
        std::swap(sys.column[b - 1], sys.column[b]);
        std::swap(sys.value[b - 1], sys.value[b]);
      }
    if (fluid) {
      double d = div_u_[i];
      if (opt_.error_compensation && !near_surface_[i]) {
        const double eps = rho_hat_[i] / rho_hat0_ - 1.0;
        d += std::abs(eps) * d - std::abs(dt * d) * eps / dt;
      }
      sys.rhs[r] = -rho0 / dt * d + (plain ? known_plain_[i] : known_[i]);  // the row is -lap p = -(rho0 / dt) D
    } else {
      sys.rhs[r] = wrhs_[i] / wsum_[i];
    }
  }
  sys.row_begin[rows_.size()] = static_cast<int>(sys.column.size());
  pin_floating_groups();
  return sys;
}

// Groups of unknowns with no path to a free-surface particle or a neighbour of known pressure (fluid
// closed in by walls, a particle pushed into a wall) have only Neumann-like rows and a singular matrix:
// the first row of each is pinned to p = 0.
void ParticlePpe::pin_floating_groups() {
  SparseSystem& sys = system_;
  reached_.assign(rows_.size(), 0);
  queue_.clear();
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (near_surface_[rows_[r]] || held_[rows_[r]]) {
      reached_[r] = 1;
      queue_.push_back(static_cast<int>(r));
    }
  pinned_ = 0;
  for (std::size_t start = 0;;) {
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      const int r = queue_[q];
      for (int k = sys.row_begin[r]; k < sys.row_begin[r + 1]; ++k)
        if (const int c = sys.column[k]; !reached_[c]) {
          reached_[c] = 1;
          queue_.push_back(c);
        }
    }
    while (start < rows_.size() && reached_[start]) ++start;
    if (start == rows_.size()) break;
    const auto r = static_cast<int>(start);  // a floating group: pin its first row
    for (int k = sys.row_begin[r]; k < sys.row_begin[r + 1]; ++k) sys.value[k] = sys.column[k] == r ? 1.0 : 0.0;
    sys.rhs[r] = 0.0;
    ++pinned_;
    reached_[r] = 1;
    queue_.assign(1, r);
  }
}

void ParticlePpe::gather(std::span<const double> p, std::vector<double>& x) const {
  x.resize(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) x[r] = p[rows_[r]];
}

void ParticlePpe::scatter(const SimState& s, const std::vector<double>& x, std::span<double> p) const {
  const auto& kind = s.particles.kind;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (kind[i] != Kind::Inflow) p[i] = unknown_[i] >= 0 ? x[unknown_[i]] : 0.0;
}

void ParticlePpe::gradient(const SimState& s, std::span<const double> p, std::span<double> gx,
                           std::span<double> gz) const {
  const std::size_t n = s.particles.size();
  std::fill(gx.begin(), gx.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
  std::fill(gz.begin(), gz.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
  Gradient grad{s.particles, p.data(), vol_.data(), gx.data(), gz.data()};
  with_kernel(s.discretisation.kernel, s.discretisation.h, [&](const auto& k) {
    for_each_pair(s.neighbours, s.particles, s.domain, k, grad);
    for_each_imaginary_pair(outflow_, s, k, scale_of(s),
                            [&](std::size_t i, const Pair& pr, double p_o, double, double vo) {
                              const double f = vo * (p_o - p[i]) * pr.F;
                              gx[i] += f * pr.dx;
                              gz[i] += f * pr.dz;
                            });
  });
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double* L = &inv_[4 * i];
    const double x = gx[i], z = gz[i];
    gx[i] = L[0] * x + L[1] * z;
    gz[i] = L[2] * x + L[3] * z;
  }
}

void ParticlePpe::stop_at_walls(SimState& s, double reach) {
  ParticleSet& ps = s.particles;
  const std::size_t n = ps.size();
  const double h = s.discretisation.h, l0 = s.discretisation.l0;
  if (stop_reach_ != reach || stop_h_ != h) {  // c at `reach` from a flat wall of lattice particles
    stop_c_ = 0.0;
    with_kernel(s.discretisation.kernel, h, [&](const auto& k) {
      const int reach_l0 = static_cast<int>(std::ceil(k.support() / l0)) + 1;
      for (int j = 0; j <= reach_l0; ++j)
        for (int i = -reach_l0; i <= reach_l0; ++i) stop_c_ += l0 * l0 * k.W(std::hypot(i * l0, reach + j * l0));
    });
    stop_reach_ = reach;
    stop_h_ = h;
  }
  zero(wall_c_, n);
  zero(wall_nx_, n);
  zero(wall_nz_, n);
  WallProximity prox{ps, 1.0 / s.fluid.rho0, wall_c_.data(), wall_nx_.data(), wall_nz_.data()};
  with_kernel(s.discretisation.kernel, h, [&](const auto& k) { for_each_pair(s.neighbours, ps, s.domain, k, prox); });
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::Fluid || wall_c_[i] <= stop_c_) continue;
    const double len = std::hypot(wall_nx_[i], wall_nz_[i]);
    if (len == 0.0) continue;
    const double ex = wall_nx_[i] / len, ez = wall_nz_[i] / len, un = ps.u[i] * ex + ps.w[i] * ez;
    if (un >= 0.0) continue;
    ps.u[i] -= un * ex;
    ps.w[i] -= un * ez;
  }
}

void ParticlePpe::laplacian(const SimState& s, std::span<const double> f, std::span<double> out) const {
  std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(s.particles.size()), 0.0);
  const double h = s.discretisation.h;
  with_kernel(s.discretisation.kernel, h, [&](const auto& k) {
    using K = std::decay_t<decltype(k)>;
    LaplacianOf<K> lap{s.particles, {k, opt_.higher_order_laplacian, 0.01 * h * h, scale_of(s)},
                       f.data(),    vol_.data(),
                       out.data(),  opt_.linear_laplacian && e_.size() >= 2 * s.particles.size() ? e_.data() : nullptr,
                       inv_.data()};
    for_each_pair(s.neighbours, s.particles, s.domain, k, lap);
  });
}

std::size_t ParticlePpe::bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&vol_,  &k_,    &gc_,         &div_r_,      &rho_hat_,    &m_,       &g_,
                        &wsum_, &wrhs_, &div_u_,      &diag_,       &diag_plain_, &known_,   &known_plain_,
                        &inv_,  &e_,    &slot_value_, &slot_plain_, &wall_c_,     &wall_nx_, &wall_nz_})
    b += v->capacity() * sizeof(double);
  for (const auto* v : {&count_, &unknown_, &cursor_, &rows_, &slot_column_, &slot_begin_})
    b += v->capacity() * sizeof(int);
  b += system_.column.capacity() * sizeof(int) + system_.value.capacity() * sizeof(double);
  return b + surface_.capacity() + near_surface_.capacity() + held_.capacity();
}

}  // namespace gs::isph
