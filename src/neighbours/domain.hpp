#pragma once
// The region particles live in, and which of its boundaries are periodic.
#include <cmath>

namespace gs {

namespace detail {
// Minimum-image separation over a period L.
inline double minimum_image(double d, double L) {
  if (d > 0.5 * L) return d - L;
  if (d < -0.5 * L) return d + L;
  return d;
}
// v brought back into [lo, hi); a non-finite v is returned as it is.
inline double wrap_into(double v, double lo, double hi) {
  if (!std::isfinite(v) || (v >= lo && v < hi)) return v;
  const double L = hi - lo;
  const double y = v - L * std::floor((v - lo) / L);
  return y < hi ? y : lo;
}
}  // namespace detail

struct Domain {
  bool periodic_x = false;
  double x_min = 0.0, x_max = 0.0;  // the period is [x_min, x_max) when periodic_x
  // Periodic in z as well (only with periodic_x: the Taylor-Green vortex); the period is [z_min, z_max).
  bool periodic_z = false;
  double z_min = 0.0, z_max = 0.0;
  [[nodiscard]] double period() const { return x_max - x_min; }
  [[nodiscard]] double period_z() const { return z_max - z_min; }
  // Minimum-image separations.
  [[nodiscard]] double wrap_dx(double dx) const { return periodic_x ? detail::minimum_image(dx, period()) : dx; }
  [[nodiscard]] double wrap_dz(double dz) const { return periodic_z ? detail::minimum_image(dz, period_z()) : dz; }
  // Coordinates brought back into the period when periodic.
  [[nodiscard]] double wrap_x(double x) const { return periodic_x ? detail::wrap_into(x, x_min, x_max) : x; }
  [[nodiscard]] double wrap_z(double z) const { return periodic_z ? detail::wrap_into(z, z_min, z_max) : z; }
};

}  // namespace gs
