#include "closures/porosity_update.hpp"

#include <cmath>

namespace gs {

void update_porosity_and_drag(ParticleSet& ps, const PorousMedium& medium, std::vector<double>& drag) {
  const std::size_t n = ps.size();
  drag.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::Fluid) {
      drag[i] = 0.0;
      continue;
    }
    const PorousMedium::Local local = medium.at(ps.x[i], ps.z[i]);
    ps.phi[i] = local.phi;
    drag[i] = local.drag.kv + local.drag.kd * std::hypot(ps.u[i], ps.w[i]);
  }
}

}  // namespace gs
