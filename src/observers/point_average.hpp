#pragma once
// Kernel sums of fluid particles at a point (x, z): the interpolation behind probes, water levels and
// (later) the averaging grid of the analysis.
#include <cmath>

#include "sim/state.hpp"

namespace gs {

struct PointSums {
  double volume = 0.0;  // sum V_b W(x - x_b), the fluid fraction; V_b = m_b / (rho_b phi_b)
  double value = 0.0;   // sum f(b) V_b W(x - x_b)
};

// Sums over the fluid particles within the kernel support of (x, z), for a field f(b).
template <class Field>
PointSums point_sums(const SimState& s, double x, double z, Field&& f) {
  const auto& ps = s.particles;
  return with_kernel(s.discretisation.kernel, s.discretisation.h, [&](const auto& k) {
    PointSums sums;
    const double r2max = k.support() * k.support();
    s.neighbours.for_each_candidate(x, z, s.domain, [&](std::uint32_t b) {
      if (ps.kind[b] != Kind::Fluid) return;
      const double dx = s.domain.wrap_dx(x - ps.x[b]), dz = s.domain.wrap_dz(z - ps.z[b]), r2 = dx * dx + dz * dz;
      if (r2 >= r2max) return;
      const double vw = ps.m[b] / (ps.rho[b] * ps.phi[b]) * k.W(std::sqrt(r2));
      sums.volume += vw;
      sums.value += f(b) * vw;
    });
    return sums;
  });
}

}  // namespace gs
