#include "observers/open_channel_series.hpp"


#include <cmath>
#include <limits>
#include <memory>

#include "observers/water_level.hpp"

namespace gs {

double section_discharge(const ParticleSet& ps, double x, double width) {
  double q = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::Fluid && std::abs(ps.x[i] - x) < 0.5 * width) q += ps.m[i] / ps.rho[i] * ps.u[i];
  return q / width;
}

namespace {
double fluid_mass(const ParticleSet& ps) {
  double m = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::Fluid) m += ps.m[i];
  return m;
}
}  // namespace

Observer open_channel_observer(const SimState& state, const OpenChannelGeometry& g, double z_b) {
  const double start = fluid_mass(state.particles);
  const double width = 8.0 * state.discretisation.l0;
  Observer o;
  o.file = "open_channel.csv";
  o.columns = {"particles_in",     "mass_in [kg/m]",    "particles_out",       "mass_out [kg/m]",
               "mass_back [kg/m]", "fluid_mass [kg/m]", "mass_balance [kg/m]", "wall_height [m]",
               "surface_x_l [m]",  "surface_x_m [m]",   "surface_x_r [m]",     "discharge_x_m [m^2/s]"};
  auto boundaries = std::make_shared<std::vector<OpenBoundary>>();
  o.measure = [=](const SimState& s) {
    const double held = fluid_mass(s.particles);
    const BoundaryFlux f = s.fixes.flux();
    s.fixes.open_boundaries(s, *boundaries);
    double wall = std::numeric_limits<double>::quiet_NaN();
    for (const OpenBoundary& b : *boundaries)
      if (b.is(OpenBoundaryKind::HydrostaticPressure)) wall = b.lattice.height;
    return std::vector<double>{static_cast<double>(f.particles_in),
                               f.mass_in,
                               static_cast<double>(f.particles_out),
                               f.mass_out,
                               f.mass_back,
                               held,
                               held - (start + f.mass_in - f.mass_out - f.mass_back),
                               wall,
                               water_level(s, g.x_l, z_b),
                               water_level(s, g.x_m, z_b),
                               water_level(s, g.x_r, z_b),
                               section_discharge(s.particles, g.x_m, width)};
  };
  return o;
}

}  // namespace gs
