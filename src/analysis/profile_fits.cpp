#include "analysis/profile_fits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace gs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Sizes equal, at least min_size points, z strictly ascending.
void check_profile(std::string_view what, std::span<const double> z, std::span<const double> v, std::size_t min_size) {
  if (z.size() != v.size())
    throw std::invalid_argument(fmt::format("{}: z has {} points but the values {}", what, z.size(), v.size()));
  if (z.size() < min_size)
    throw std::invalid_argument(
        fmt::format("{}: the profile needs at least {} points, got {}", what, min_size, z.size()));
  for (std::size_t i = 1; i < z.size(); ++i) {
    if (!(z[i] > z[i - 1]))
      throw std::invalid_argument(
          fmt::format("{}: z must be strictly ascending (z[{}] = {} after {})", what, i, z[i], z[i - 1]));
  }
}

bool covers(std::span<const double> z, double x) { return x >= z.front() && x <= z.back(); }

// Linear interpolation of v(z) at x, z.front() <= x <= z.back(), z of at least two points.
double interpolate(std::span<const double> z, std::span<const double> v, double x) {
  const auto above = std::upper_bound(z.begin(), z.end(), x);
  const auto k = std::clamp<std::size_t>(static_cast<std::size_t>(above - z.begin()), 1, z.size() - 1);
  const double t = (x - z[k - 1]) / (z[k] - z[k - 1]);
  return v[k - 1] + t * (v[k] - v[k - 1]);
}

// R^2 = 1 - SS_res / SS_tot with the observations' own mean; NaN if SS_tot is zero (under two distinct values).
double r_squared(std::span<const double> observed, std::span<const double> predicted) {
  if (observed.empty()) return kNaN;
  double mean = 0.0;
  for (double o : observed) mean += o;
  mean /= static_cast<double>(observed.size());
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    ss_res += (observed[i] - predicted[i]) * (observed[i] - predicted[i]);
    ss_tot += (observed[i] - mean) * (observed[i] - mean);
  }
  return ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : kNaN;
}

// Least-squares slope b of y = a + b x.
double regression_slope(std::span<const double> x, std::span<const double> y) {
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(y.size());
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

// Y = alpha s, s = 1 / (1 + e^{-beta X}) (Eq. 10).
double logistic(double beta, double x) { return 1.0 / (1.0 + std::exp(-beta * x)); }

// Least squares sum of Eq. (10) over the points (x, y).
double sigmoid_sse(std::span<const double> x, std::span<const double> y, double alpha, double beta) {
  double sse = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - alpha * logistic(beta, x[i]);
    sse += r * r;
  }
  return sse;
}

}  // namespace

LogLawFit fit_log_law(std::span<const double> z, std::span<const double> u, double z_t, double z_c, double z_max,
                      double kappa, double step) {
  check_profile("fit_log_law", z, u, 2);
  if (!(z_t < z_c)) throw std::invalid_argument("fit_log_law: the trough z_t must lie below the crest z_c");
  if (!(kappa > 0.0) || !(step > 0.0)) throw std::invalid_argument("fit_log_law: kappa and the z_d step must be > 0");
  if (!covers(z, z_c)) throw std::invalid_argument(fmt::format("fit_log_law: z_c = {} lies outside the profile", z_c));
  const double u_c = interpolate(z, u, z_c);
  std::vector<double> zf, uf;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] > z_c && z[i] <= z_max) {
      zf.push_back(z[i]);
      uf.push_back(u[i]);
    }
  }
  if (zf.size() < 3)
    throw std::invalid_argument(
        fmt::format("fit_log_law: {} points with z_c < z <= z_max, need at least 3", zf.size()));

  LogLawFit best;
  best.r2 = -std::numeric_limits<double>::infinity();
  best.points = static_cast<int>(zf.size());
  std::vector<double> x(zf.size()), predicted(zf.size());
  for (int k = 0;; ++k) {
    const double z_d = z_t + k * step;
    if (!(z_d < z_c)) break;
    // u - u_c = u_* x with x = ln((z - z_d) / (z_c - z_d)) / kappa: u_* = sum x (u - u_c) / sum x^2.
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < zf.size(); ++i) {
      x[i] = std::log((zf[i] - z_d) / (z_c - z_d)) / kappa;
      sxy += x[i] * (uf[i] - u_c);
      sxx += x[i] * x[i];
    }
    const double u_star = sxy / sxx;
    for (std::size_t i = 0; i < zf.size(); ++i) predicted[i] = u_c + u_star * x[i];
    const double r2 = r_squared(uf, predicted);
    if (std::isnan(r2)) throw std::invalid_argument("fit_log_law: the profile is constant above z_c");
    if (r2 > best.r2) {
      best.z_d = z_d;
      best.u_star = u_star;
      best.r2 = r2;
    }
  }
  best.relative_z_d = (best.z_d - z_t) / (z_c - z_t);
  return best;
}

double sigmoid_argument(SigmoidArgument form, double x) { return form == SigmoidArgument::Cubic ? x + x * x * x : x; }

SigmoidFit fit_sigmoid(std::span<const double> z, std::span<const double> u, double z_t, double z_c, double u_star,
                       SigmoidArgument form) {
  check_profile("fit_sigmoid", z, u, 3);
  if (!(z_t < z_c)) throw std::invalid_argument("fit_sigmoid: the trough z_t must lie below the crest z_c");
  if (!(u_star != 0.0) || !std::isfinite(u_star)) throw std::invalid_argument("fit_sigmoid: u_star must be nonzero");
  const double delta_s = z_c - z_t, z_a = z_t + 0.5 * delta_s;
  std::vector<double> zf, x, y;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] >= z_t && z[i] <= z_c) {
      zf.push_back(z[i]);
      x.push_back(sigmoid_argument(form, (z[i] - z_a) / delta_s));  // the fit is in g(X)
      y.push_back(u[i] / u_star);
    }
  }
  if (x.size() < 3)
    throw std::invalid_argument(fmt::format("fit_sigmoid: {} points with z_t <= z <= z_c, need at least 3", x.size()));
  if (!(y.back() != 0.0)) throw std::invalid_argument("fit_sigmoid: u is zero at the top of the roughness layer");

  // Start: Y near z_c approximates alpha and the mean slope dY/dX approximates the slope alpha beta / 4 at
  // z_a, giving beta; then alpha is the linear least-squares amplitude for that beta.
  double beta = 4.0 * regression_slope(x, y) / y.back();
  double ss = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double s = logistic(beta, x[i]);
    ss += s * s;
    sy += s * y[i];
  }
  double alpha = sy / ss;

  // Levenberg-Marquardt on r_i = Y_i - alpha s_i (x_i = g(X_i)): J = [s_i, alpha x_i s_i (1 - s_i)], damping
  // lambda diag(J^T J).
  constexpr int kMaxIterations = 500;
  constexpr double kTolerance = 1e-12, kMaxDamping = 1e16;
  double sse = sigmoid_sse(x, y, alpha, beta), lambda = 1e-3;
  bool converged = false;
  for (int it = 0; it < kMaxIterations && !converged; ++it) {
    double h11 = 0.0, h12 = 0.0, h22 = 0.0, g1 = 0.0, g2 = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double s = logistic(beta, x[i]), r = y[i] - alpha * s;
      const double j1 = s, j2 = alpha * x[i] * s * (1.0 - s);
      h11 += j1 * j1;
      h12 += j1 * j2;
      h22 += j2 * j2;
      g1 += j1 * r;
      g2 += j2 * r;
    }
    while (true) {
      const double a11 = h11 * (1.0 + lambda), a22 = h22 * (1.0 + lambda), det = a11 * a22 - h12 * h12;
      const double d_alpha = (g1 * a22 - g2 * h12) / det, d_beta = (a11 * g2 - h12 * g1) / det;
      const double trial = sigmoid_sse(x, y, alpha + d_alpha, beta + d_beta);
      if (trial <= sse) {
        alpha += d_alpha;
        beta += d_beta;
        sse = trial;
        lambda = std::max(lambda / 10.0, 1e-12);
        converged =
            std::abs(d_alpha) <= kTolerance * std::abs(alpha) && std::abs(d_beta) <= kTolerance * std::abs(beta);
        break;
      }
      lambda *= 10.0;
      if (lambda > kMaxDamping) {  // no step lowers the sum: at its minimum to rounding
        converged = true;
        break;
      }
    }
  }
  if (!converged) throw std::runtime_error("fit_sigmoid: Levenberg-Marquardt did not converge");

  SigmoidFit fit;
  fit.form = form;
  fit.alpha = alpha;
  fit.beta = beta;
  std::vector<double> predicted(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) predicted[i] = alpha * logistic(beta, x[i]);
  const auto lower = static_cast<std::size_t>(std::upper_bound(zf.begin(), zf.end(), z_a) - zf.begin());
  const std::span<const double> ys(y), ps(predicted);
  fit.r2_lower = r_squared(ys.first(lower), ps.first(lower));
  fit.r2_upper = r_squared(ys.subspan(lower), ps.subspan(lower));
  fit.r2 = r_squared(ys, ps);
  return fit;
}

SigmoidValue sigmoid_profile(double z, double alpha, double beta, double z_t, double z_c, double u_star,
                             SigmoidArgument form) {
  if (!(z_t < z_c)) throw std::invalid_argument("sigmoid_profile: the trough z_t must lie below the crest z_c");
  const double delta_s = z_c - z_t, x = (z - (z_t + 0.5 * delta_s)) / delta_s;
  const double slope = form == SigmoidArgument::Cubic ? 1.0 + 3.0 * x * x : 1.0;  // g'(X)
  const double s = logistic(beta, sigmoid_argument(form, x));  // e^{-beta g} / (1 + e^{-beta g})^2 = s (1 - s)
  return {u_star * alpha * s, u_star * alpha * beta * slope * s * (1.0 - s) / delta_s};
}

ProfileError layer_rmse(std::span<const double> z_model, std::span<const double> model, std::span<const double> z_ref,
                        std::span<const double> ref, double z_lo, double z_hi) {
  check_profile("layer_rmse (model)", z_model, model, 2);
  check_profile("layer_rmse (reference)", z_ref, ref, 1);
  ProfileError e;
  double sum = 0.0;
  for (std::size_t i = 0; i < z_ref.size(); ++i) {
    if (z_ref[i] < z_lo || z_ref[i] > z_hi || !covers(z_model, z_ref[i])) continue;
    const double d = interpolate(z_model, model, z_ref[i]) - ref[i];
    sum += d * d;
    ++e.points;
  }
  if (e.points == 0)
    throw std::invalid_argument(fmt::format("layer_rmse: no reference point in [{}, {}] within the model", z_lo, z_hi));
  e.value = std::sqrt(sum / e.points);
  return e;
}

std::vector<double> moving_average_3(std::span<const double> values) {
  std::vector<double> s(values.begin(), values.end());
  for (std::size_t i = 1; i + 1 < values.size(); ++i) s[i] = (values[i - 1] + values[i] + values[i + 1]) / 3.0;
  return s;
}

std::vector<double> profile_gradient(std::span<const double> z, std::span<const double> u) {
  check_profile("profile_gradient", z, u, 2);
  const std::size_t n = z.size();
  if (n == 2) {
    const double g = (u[1] - u[0]) / (z[1] - z[0]);
    return {g, g};
  }
  std::vector<double> g(n);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double hm = z[i] - z[i - 1], hp = z[i + 1] - z[i];
    g[i] = -hp / (hm * (hm + hp)) * u[i - 1] + (hp - hm) / (hm * hp) * u[i] + hm / (hp * (hm + hp)) * u[i + 1];
  }
  {
    const double h1 = z[1] - z[0], h2 = z[2] - z[1];
    g[0] = -(2.0 * h1 + h2) / (h1 * (h1 + h2)) * u[0] + (h1 + h2) / (h1 * h2) * u[1] - h1 / (h2 * (h1 + h2)) * u[2];
  }
  {
    const double h1 = z[n - 2] - z[n - 3], h2 = z[n - 1] - z[n - 2];
    g[n - 1] = h2 / (h1 * (h1 + h2)) * u[n - 3] - (h1 + h2) / (h1 * h2) * u[n - 2] +
               (2.0 * h2 + h1) / (h2 * (h1 + h2)) * u[n - 1];
  }
  return g;
}

ProfileError mean_relative_error(std::span<const double> z_model, std::span<const double> model,
                                 std::span<const double> z_ref, std::span<const double> ref, double tiny) {
  check_profile("mean_relative_error (model)", z_model, model, 2);
  check_profile("mean_relative_error (reference)", z_ref, ref, 1);
  double largest = 0.0;
  for (double r : ref) largest = std::max(largest, std::abs(r));
  const double threshold = tiny * largest;
  ProfileError e;
  double sum = 0.0;
  for (std::size_t i = 0; i < z_ref.size(); ++i) {
    if (!(std::abs(ref[i]) > threshold) || !covers(z_model, z_ref[i])) continue;
    sum += std::abs(interpolate(z_model, model, z_ref[i]) - ref[i]) / std::abs(ref[i]);
    ++e.points;
  }
  if (e.points == 0) throw std::invalid_argument("mean_relative_error: no usable reference point within the model");
  e.value = sum / e.points;
  return e;
}

double convergence_rate(std::span<const double> l0, std::span<const double> er) {
  if (l0.size() != er.size())
    throw std::invalid_argument(fmt::format("convergence_rate: {} spacings but {} errors", l0.size(), er.size()));
  if (l0.size() < 2) throw std::invalid_argument("convergence_rate: needs at least two (l0, Er) pairs");
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < l0.size(); ++i) {
    if (!(l0[i] > 0.0) || !(er[i] > 0.0))
      throw std::invalid_argument(fmt::format("convergence_rate: l0 = {} and Er = {} must be > 0", l0[i], er[i]));
    lx.push_back(std::log(l0[i]));
    ly.push_back(std::log(er[i]));
  }
  if (std::all_of(lx.begin(), lx.end(), [&](double v) { return v == lx.front(); }))
    throw std::invalid_argument("convergence_rate: needs at least two distinct l0");
  return regression_slope(lx, ly);
}

}  // namespace gs
