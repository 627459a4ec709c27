#pragma once
// Smoothing kernels in 2D, both with support radius 2h.
// Each kernel gives W(r) and F(r) = (1/r) dW/dr, so that grad_a W_ab = r_ab * F(|r_ab|).
#include <algorithm>
#include <numbers>
#include <string_view>
#include <utility>

namespace gs {

// Cubic spline of Monaghan & Lattanzio (1985), 2D normalisation 10/(7 pi h^2).
struct CubicSpline {
  static constexpr double norm = 10.0 / (7.0 * std::numbers::pi);
  double h, inv_h, sigma, sigma_h2;
  explicit CubicSpline(double h_) : CubicSpline(h_, 1.0 / h_) {}
  // With 1/h known: no division (pair loops with a smoothing length per pair).
  CubicSpline(double h_, double inv_h_)
      : h(h_), inv_h(inv_h_), sigma(norm * inv_h_ * inv_h_), sigma_h2(sigma * inv_h_ * inv_h_) {}
  [[nodiscard]] double support() const { return 2.0 * h; }
  [[nodiscard]] double W(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma * 0.25 * t * t * t;
    }
    return 0.0;
  }
  [[nodiscard]] double F(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return sigma_h2 * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * sigma_h2 * t * t / q;
    }
    return 0.0;
  }
};

// Wendland C2 in 2D: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1).
struct WendlandC2 {
  static constexpr double norm = 7.0 / (4.0 * std::numbers::pi);
  double h, inv_h, sigma, sigma_h2;
  explicit WendlandC2(double h_) : WendlandC2(h_, 1.0 / h_) {}
  // With 1/h known: no division (pair loops with a smoothing length per pair).
  WendlandC2(double h_, double inv_h_)
      : h(h_), inv_h(inv_h_), sigma(norm * inv_h_ * inv_h_), sigma_h2(sigma * inv_h_ * inv_h_) {}
  [[nodiscard]] double support() const { return 2.0 * h; }
  [[nodiscard]] double W(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return sigma * t2 * t2 * (2.0 * q + 1.0);
  }
  [[nodiscard]] double F(double r) const {
    const double q = r * inv_h;
    const double t = 1.0 - 0.5 * q;
    return q < 2.0 ? -5.0 * sigma_h2 * t * t * t : 0.0;
  }
};

enum class KernelType { CubicSpline, WendlandC2 };

// Calls f with the concrete kernel, so that pair loops are compiled once per kernel
// and never pay for a virtual call per pair.
template <class Fn>
decltype(auto) with_kernel(KernelType type, double h, Fn&& f) {
  if (type == KernelType::WendlandC2) return std::forward<Fn>(f)(WendlandC2(h));
  return std::forward<Fn>(f)(CubicSpline(h));
}

}  // namespace gs
