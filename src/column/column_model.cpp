#include "column/column_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gs {

namespace {

// Thomas algorithm: a_i u_{i-1} + b_i u_i + c_i u_{i+1} = d_i.
void solve_tridiagonal(std::vector<double>& a, std::vector<double>& b, std::vector<double>& c, std::vector<double>& d,
                       std::vector<double>& x) {
  const std::size_t n = b.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double m = a[i] / b[i - 1];
    b[i] -= m * c[i - 1];
    d[i] -= m * d[i - 1];
  }
  x[n - 1] = d[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = (d[i] - c[i] * x[i + 1]) / b[i];
}

}  // namespace

ColumnProfile solve_column(const ColumnInput& in) {
  const BedClosures& bed = *in.bed;
  if (!(in.z_ws > bed.z_c()))
    throw std::invalid_argument("column: the water surface must lie above the roughness crest");
  const int n = in.cells;
  const double dz = (in.z_ws - bed.z_b) / n;
  const TurbulenceClosure turbulence = bed.turbulence_closure(in.z_ws, in.l0);
  std::vector<double> zc(n), phic(n), kv(n), kd(n), zf(n + 1), phif(n + 1), lf(n + 1);
  for (int i = 0; i < n; ++i) {
    zc[i] = bed.z_b + (i + 0.5) * dz;
    phic[i] = bed.porosity(zc[i]);
    const auto k = bed.drag.coefficients(phic[i], bed.in_roughness_layer(zc[i]));
    kv[i] = k.kv;
    kd[i] = k.kd;
  }
  for (int f = 0; f <= n; ++f) {
    zf[f] = bed.z_b + f * dz;
    phif[f] = bed.porosity(zf[f]);
    lf[f] = turbulence.length(zf[f]);
  }
  const double force = in.force;
  std::vector<double> u(n, 0.0), flux(n), dflux(n + 1, 0.0), step(n), a(n), b(n), c(n), r(n);
  // Newton's method on the cell residuals
  //   R_i = (F_{i+1/2} - F_{i-1/2}) / dz + phi_i (g S0 - (kv + kd |u_i|) u_i),
  //   F = phi_f (nu0 + l_f^2 |g|) g, g = du/dz at the face (u = 0 at z_b, F = 0 at z_ws).
  // The flux derivative dF/dg = phi_f (nu0 + 2 l_f^2 |g|) is replaced by phi_f (nu0 + k l_f^2 |g|), k from a
  // Picard-like 1.5 l^2 |g| in the first iteration, nearing Newton's 2 l^2 |g| within a few: from
  // u = 0, pure Newton steps overshoot.
  ColumnProfile out;
  double damping = 1.0;
  auto face_gradient = [&](int f) { return f == 0 ? u[0] / (0.5 * dz) : (u[f] - u[f - 1]) / dz; };
  auto compute_fluxes = [&] {
    for (int f = 0; f < n; ++f) {
      const double g = face_gradient(f), l2 = lf[f] * lf[f];
      flux[f] = phif[f] * (in.nu0 + l2 * std::abs(g)) * g;
      dflux[f] = phif[f] * (in.nu0 + (1.0 + 1.0 / (1.0 + damping)) * l2 * std::abs(g));
    }
  };
  for (int it = 1; it <= 500; ++it) {
    compute_fluxes();
    for (int i = 0; i < n; ++i) {
      const double f_hi = i == n - 1 ? 0.0 : flux[i + 1];
      r[i] = -((f_hi - flux[i]) / dz + phic[i] * (force - (kv[i] + kd[i] * std::abs(u[i])) * u[i]));
      const double d_lo = (i == 0 ? dflux[0] / (0.5 * dz) : dflux[i] / dz) / dz;
      const double d_hi = (i == n - 1 ? 0.0 : dflux[i + 1] / dz) / dz;
      a[i] = i == 0 ? 0.0 : d_lo;
      c[i] = d_hi;
      b[i] = -(d_lo + d_hi) - phic[i] * (kv[i] + 2.0 * kd[i] * std::abs(u[i]));
    }
    solve_tridiagonal(a, b, c, r, step);
    double change = 0.0, scale = 0.0;
    for (int i = 0; i < n; ++i) {
      u[i] += step[i];
      change = std::max(change, std::abs(step[i]));
      scale = std::max(scale, std::abs(u[i]));
    }
    damping *= 0.5;
    out.iterations = it;
    if (change <= 1e-12 * scale) {
      out.converged = true;
      break;
    }
  }
  if (!out.converged) throw std::runtime_error("column: Newton's method did not converge in 500 iterations");

  compute_fluxes();
  out.z_ws = in.z_ws;
  out.z = zc;
  out.u = u;
  out.phi = phic;
  out.dudz.resize(n);
  out.mixing_length.resize(n);
  out.stress.resize(n);
  for (int i = 0; i < n; ++i) {
    const double g_lo = face_gradient(i), g_hi = i == n - 1 ? 0.0 : face_gradient(i + 1);
    const double f_hi = i == n - 1 ? 0.0 : flux[i + 1];
    out.dudz[i] = 0.5 * (g_lo + g_hi);
    out.stress[i] = in.rho * 0.5 * (flux[i] + f_hi) / phic[i];
    out.mixing_length[i] = turbulence.length(zc[i]);
    out.discharge += phic[i] * u[i] * dz;
  }
  return out;
}

ColumnProfile solve_column_for_discharge(ColumnInput in, double q) {
  if (!(q > 0.0)) throw std::invalid_argument("column: the discharge must be positive");
  double lo = in.bed->z_c() + 1e-4, hi = in.bed->z_c() + 5.0;
  in.z_ws = hi;
  if (solve_column(in).discharge < q)
    throw std::invalid_argument(fmt::format("column: {} m^2/s needs more than 5 m of water", q));
  in.z_ws = lo;
  if (const double q_lo = solve_column(in).discharge; q_lo > q)
    throw std::invalid_argument(fmt::format(
        "column: {} m^2/s is less than the {:.3g} m^2/s the bed carries with the water at its crest", q, q_lo));
  for (int k = 0; k < 60 && hi - lo > 1e-7; ++k) {
    in.z_ws = 0.5 * (lo + hi);
    (solve_column(in).discharge < q ? lo : hi) = in.z_ws;
  }
  in.z_ws = 0.5 * (lo + hi);
  return solve_column(in);
}

double interpolate_profile(const ColumnProfile& p, double z) {
  const double z_b = p.z.front() - 0.5 * (p.z[1] - p.z.front());
  if (z <= p.z.front()) return p.u.front() * std::max(0.0, z - z_b) / (p.z.front() - z_b);
  for (std::size_t i = 1; i < p.z.size(); ++i)
    if (z <= p.z[i]) return p.u[i - 1] + (p.u[i] - p.u[i - 1]) * (z - p.z[i - 1]) / (p.z[i] - p.z[i - 1]);
  return p.u.back();
}

}  // namespace gs
