#include "wcsph/imaginary_wall_force.hpp"

#include <cmath>

namespace gs::wcsph {

void add_imaginary_wall_force(const SimState& state, const OpenBoundary& boundary, double* ax, double* az) {
  const auto& ps = state.particles;
  const ImaginaryLattice& wall = boundary.lattice;
  const double h = state.discretisation.h, dv = wall.volume();
  const double rho_g = state.fluid.rho0 * std::abs(state.fluid.gz);
  const bool relaxing = boundary.relaxing_factor == RelaxingFactor::Linear;
  const std::vector<double>& scale = state.neighbours.smoothing_scale();
  const std::size_t n = ps.size();
  with_kernel(state.discretisation.kernel, h, [&](const auto& kernel) {
    using Kernel = std::decay_t<decltype(kernel)>;
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
      if (ps.kind[a] != Kind::Fluid) continue;
      const double sa = scale.empty() ? 1.0 : scale[a];
      const double gap = wall.x_line - ps.x[a];
      if (gap <= 0.0 || gap >= 2.0 * h * sa) continue;
      const double F_o = relaxing ? gap / (2.0 * h * sa) : 1.0;
      const double sab = 0.5 * (sa + 1.0);
      const Kernel k(h * sab, kernel.inv_h / sab);
      double sx = 0.0, sz = 0.0;
      wall.for_each(ps.x[a], ps.z[a], k.support(), [&](double dx, double dz, double z_o) {
        const double f = k.F(std::sqrt(dx * dx + dz * dz)) * (ps.p[a] + wall.pressure(rho_g, z_o));
        sx += f * dx;
        sz += f * dz;
      });
      const double c = -F_o * dv / ps.rho[a];  // Eq. (8)
      ax[a] += c * sx;
      az[a] += c * sz;
    }
  });
}

}  // namespace gs::wcsph
