#include "observers/diagnostics.hpp"

#include <cmath>

#include "observers/point_average.hpp"

namespace gs {

Diagnostics measure(const SimState& s) {
  const auto& ps = s.particles;
  Diagnostics d;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == Kind::Wall)
      d.max_wall_density_variation = std::max(d.max_wall_density_variation, std::abs(ps.rho[i] / s.fluid.rho0 - 1.0));
    if (ps.kind[i] != Kind::Fluid) continue;
    d.kinetic += 0.5 * ps.m[i] * (ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
    d.potential -= ps.m[i] * (s.fluid.gx * ps.x[i] + s.fluid.gz * ps.z[i]);
    d.fluid_mass += ps.m[i];
    ++d.fluid_count;
    d.max_density_variation = std::max(d.max_density_variation, std::abs(ps.rho[i] / s.fluid.rho0 - 1.0));
  }
  const auto& nl = s.neighbours;
  if (nl.built() && d.fluid_count > 0) {
    const double r2max = nl.support() * nl.support();
    std::size_t count = 0;
    for (std::size_t a = 0; a < ps.size(); ++a)
      for (auto n = nl.offsets()[a]; n < nl.offsets()[a + 1]; ++n) {
        const auto b = nl.partners()[n];
        const double dx = s.domain.wrap_dx(ps.x[a] - ps.x[b]), dz = s.domain.wrap_dz(ps.z[a] - ps.z[b]);
        if (dx * dx + dz * dz >= r2max) continue;
        count += (ps.kind[a] == Kind::Fluid) + (ps.kind[b] == Kind::Fluid);
      }
    d.mean_neighbours = static_cast<double>(count) / static_cast<double>(d.fluid_count);
  }
  return d;
}

double probe_pressure(const SimState& s, double x, double z) {
  const auto sums = point_sums(s, x, z, [&](std::uint32_t b) { return s.particles.p[b]; });
  return sums.volume > 0.0 ? sums.value / sums.volume : 0.0;
}

}  // namespace gs
