#pragma once
// The region particles live in, and which of its boundaries are periodic.
#include <cmath>

namespace gs {

struct Domain {
  bool periodic_x = false;
  double x_min = 0.0, x_max = 0.0;  // the period is [x_min, x_max) when periodic_x
  // Periodic in z as well (only with periodic_x: the Taylor-Green vortex); the period is [z_min, z_max).
  bool periodic_z = false;
  double z_min = 0.0, z_max = 0.0;
  [[nodiscard]] double period() const { return x_max - x_min; }
  [[nodiscard]] double period_z() const { return z_max - z_min; }
  // Minimum-image separation along z.
  [[nodiscard]] double wrap_dz(double dz) const {
    if (!periodic_z) return dz;
    const double L = period_z();
    if (dz > 0.5 * L) return dz - L;
    if (dz < -0.5 * L) return dz + L;
    return dz;
  }
  // Brings a coordinate back into [z_min, z_max) when periodic in z.
  [[nodiscard]] double wrap_z(double z) const {
    if (!periodic_z || !std::isfinite(z) || (z >= z_min && z < z_max)) return z;
    const double L = period_z();
    const double y = z - L * std::floor((z - z_min) / L);
    return y < z_max ? y : z_min;
  }
  // Minimum-image separation along x.
  [[nodiscard]] double wrap_dx(double dx) const {
    if (!periodic_x) return dx;
    const double L = period();
    if (dx > 0.5 * L) return dx - L;
    if (dx < -0.5 * L) return dx + L;
    return dx;
  }
  // Brings a coordinate back into [x_min, x_max); a non-finite one is returned as it is.
  [[nodiscard]] double wrap_x(double x) const {
    if (!periodic_x || !std::isfinite(x) || (x >= x_min && x < x_max)) return x;
    const double L = period();
    const double y = x - L * std::floor((x - x_min) / L);
    return y < x_max ? y : x_min;
  }
};

}  // namespace gs
