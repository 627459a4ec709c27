#include "wcsph/outlet_wall_pressure.hpp"

#include <cmath>
#include <type_traits>

namespace gs::wcsph {

void set_outlet_wall_pressure(SimState& state, const OpenBoundary& boundary, const EquationOfState& eos,
                              double* drho) {
  auto& ps = state.particles;
  const double h = state.discretisation.h;
  const double rho_g = state.fluid.rho0 * std::abs(state.fluid.gz);
  const std::vector<double>& scale = state.neighbours.smoothing_scale();
  const bool widest_pair = boundary.relaxing_factor == RelaxingFactor::None;
  const double s_max = state.neighbours.largest_smoothing_scale();
  const std::size_t n = ps.size();
  with_kernel(state.discretisation.kernel, h, [&](const auto& kernel) {
    using Kernel = std::decay_t<decltype(kernel)>;
#pragma omp parallel for schedule(static)
    for (std::size_t w = 0; w < n; ++w) {
      if (ps.kind[w] != Kind::Wall) continue;
      const double sw = scale.empty() ? 1.0 : scale[w];
      const double reach = kernel.support() * (widest_pair ? 0.5 * (sw + s_max) : sw);
      if (ps.x[w] + reach <= boundary.line) continue;
      double sum_w = 0.0, sum_p = 0.0;
      state.neighbours.for_each_candidate(ps.x[w], ps.z[w], state.domain, [&](std::uint32_t f) {
        if (ps.kind[f] != Kind::Fluid) return;
        const double sab = scale.empty() ? 1.0 : 0.5 * (sw + scale[f]);
        const Kernel k(h * sab, kernel.inv_h / sab);
        const double dx = state.domain.wrap_dx(ps.x[w] - ps.x[f]), dz = ps.z[w] - ps.z[f];
        const double r2 = dx * dx + dz * dz;
        if (r2 >= k.support() * k.support()) return;
        const double W = k.W(std::sqrt(r2));
        sum_w += W;
        sum_p += W * (ps.p[f] + rho_g * (ps.z[f] - ps.z[w]));
      });
      drho[w] = 0.0;
      if (sum_w <= 0.0) continue;
      ps.p[w] = sum_p / sum_w;
      ps.rho[w] = eos.density(ps.p[w]);
    }
  });
}

}  // namespace gs::wcsph
