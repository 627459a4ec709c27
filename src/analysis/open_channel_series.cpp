#include "analysis/open_channel_series.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "analysis/water_level.hpp"
#include "boundaries/imaginary_wall.hpp"
#include "boundaries/porous_inflow.hpp"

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

Observer open_channel_observer(const SimState& state, const OpenChannelGeometry& g) {
  const auto* inflow = state.fixes.find<PorousInflow>();
  const auto* outflow = state.fixes.find<ImaginaryWallOutflow>();
  if (!inflow || !outflow) throw std::logic_error("open_channel_observer: the state has no open boundaries");
  const double start = fluid_mass(state.particles);
  const double width = 8.0 * state.discretisation.l0;
  Observer o;
  o.file = "open_channel.csv";
  o.columns = {"particles_in",     "mass_in [kg/m]",    "particles_out",       "mass_out [kg/m]",
               "mass_back [kg/m]", "fluid_mass [kg/m]", "mass_balance [kg/m]", "wall_height [m]",
               "surface_x_l [m]",  "surface_x_m [m]",   "surface_x_r [m]",     "discharge_x_m [m^2/s]"};
  o.measure = [=](const SimState& s) {
    const double held = fluid_mass(s.particles);
    return std::vector<double>{static_cast<double>(inflow->particles_in()),
                               inflow->mass_in(),
                               static_cast<double>(outflow->particles_out()),
                               outflow->mass_out(),
                               inflow->mass_back(),
                               held,
                               held - (start + inflow->mass_in() - outflow->mass_out() - inflow->mass_back()),
                               outflow->wall_height(),
                               water_level(s, g.x_l, outflow->spec().z_b),
                               water_level(s, g.x_m, outflow->spec().z_b),
                               water_level(s, g.x_r, outflow->spec().z_b),
                               section_discharge(s.particles, g.x_m, width)};
  };
  // The controlled wall's freeze (issue 4, item 3: the value it found, and whether the surface was level).
  if (outflow->spec().control) {
    auto told = std::make_shared<bool>(false);
    o.note = [=](const SimState&) {
      if (*told || !outflow->frozen()) return std::string();
      *told = true;
      const auto& surface = outflow->surface();
      const OutflowControl& c = *outflow->spec().control;
      return fmt::format(
          "imaginary wall: H_ow frozen at {:.4f} m at t = {:.4g} s ({}); the surface fell {:.1f} mm from X_l to X_r "
          "at the last adjustment",
          outflow->wall_height(), outflow->frozen_at(),
          outflow->froze_level()
              ? fmt::format("surface level and depth steady within {:.1f} mm for {} adjustments", 1e3 * c.tolerance,
                            c.settle)
              : fmt::format("end of the spin-up, before the surface was level and the depth steady within {:.1f} mm",
                            1e3 * c.tolerance),
          1e3 * (surface[0] - surface[2]));
    };
  }
  return o;
}

}  // namespace gs
