#include "geometry/open_channel.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace gs {

OpenChannelGeometry open_channel_geometry(const OpenChannelSpec& s, double l0) {
  if (!(s.z_t > s.z_b) || !(s.z_c > s.z_t) || !(s.z_ws > s.z_c))
    throw std::invalid_argument("open channel: the levels must rise z_b < z_t < z_c < z_ws");
  if (!(s.discharge > 0.0) || !(s.inflow_porosity > 0.0 && s.inflow_porosity <= 1.0))
    throw std::invalid_argument("open channel: the discharge must be positive and the inflow porosity in (0, 1]");
  OpenChannelGeometry g;
  g.inflow_depth = (s.z_t - s.z_b) + s.inflow_depth_factor * (s.z_ws - s.z_t);
  g.inflow_surface = s.z_b + g.inflow_depth;
  g.free_flow_depth = s.z_ws - s.z_c;
  g.x_1 = g.x_in + s.transition_start * g.free_flow_depth;
  g.x_2 = g.x_in + s.transition_end * g.free_flow_depth;
  g.x_out = g.x_in + s.length_factor * g.inflow_depth;
  g.x_l = g.x_in + s.zone_start * g.inflow_depth;
  g.x_r = g.x_in + s.zone_end * g.inflow_depth;
  g.x_m = 0.5 * (g.x_l + g.x_r);
  if (!(g.x_1 < g.x_2 && g.x_2 < g.x_l && g.x_r < g.x_out))
    throw std::invalid_argument(
        fmt::format("open channel: the transition [{:.4g}, {:.4g}] m and the measuring zone [{:.4g}, {:.4g}] m must "
                    "follow each other inside the domain [0, {:.4g}] m",
                    g.x_1, g.x_2, g.x_l, g.x_r, g.x_out));
  const double spacing = l0 / std::sqrt(s.inflow_porosity);
  g.rows = std::max(1, static_cast<int>(std::lround(g.inflow_depth / spacing - 0.5)));
  g.row_spacing = g.inflow_depth / (g.rows + 0.5);
  g.column_spacing = spacing;
  g.inflow_velocity = s.discharge / (s.inflow_porosity * g.rows * g.row_spacing);
  return g;
}

Layout open_channel_layout(const OpenChannelSpec& s, const OpenChannelGeometry& g, const WallSpec& walls,
                           int outflow_layers, const FluidProperties& fluid, const PorousMedium& bed) {
  const double l0 = walls.l0, rho0 = fluid.rho0, gz = std::abs(fluid.gz), top = g.inflow_surface;
  auto hydrostatic = [&](double z) { return rho0 * gz * std::max(0.0, top - z); };
  Layout out;
  auto& ps = out.particles;
  const double phi_in = s.inflow_porosity, sx = g.column_spacing, sz = g.row_spacing;
  const double m_in = rho0 * phi_in * sx * sz;
  auto add = [&](Kind k, double x, double z, double mass, double phi) {
    ps.add(k, x, z, mass, rho0, phi);
    ps.p.back() = hydrostatic(z);
  };
  // The dummies, and the fluid on their lattice up to halfway through the transition.
  const int columns_a = std::max(1, static_cast<int>(std::lround(0.5 * (g.x_1 + g.x_2 - 2.0 * g.x_in) / sx)));
  const double x_split = g.x_in + columns_a * sx;
  for (int j = 1; j <= g.rows; ++j) {
    const double z = s.z_b + j * sz;
    for (int k = 0; k < s.inflow_layers; ++k) {
      add(Kind::Inflow, g.x_in - (k + 0.5) * sx, z, m_in, phi_in);
      ps.u.back() = g.inflow_velocity;
    }
    for (int i = 0; i < columns_a; ++i) add(Kind::Fluid, g.x_in + (i + 0.5) * sx, z, m_in, phi_in);
  }
  // The bed's rows beyond: each row spaced by l0 / sqrt(phi) at the porosity half a spacing above the
  // previous one, as in the uniform channel, and its particles likewise along the row.
  const double length_b = g.x_out - x_split;
  double z = s.z_b;
  std::vector<double> rows;
  for (;;) {
    const double dz = l0 / std::sqrt(bed.porosity(z + 0.5 * l0 / std::sqrt(bed.porosity(z))));
    if (z + dz > top - 0.5 * l0 + 1e-9) break;
    z += dz;
    rows.push_back(z);
  }
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const double lo = 0.5 * ((j == 0 ? s.z_b : rows[j - 1]) + rows[j]);
    const double hi = j + 1 == rows.size() ? rows[j] + 0.5 * l0 : 0.5 * (rows[j] + rows[j + 1]);
    const double phi = bed.porosity(rows[j]);
    const int n = std::max(1, static_cast<int>(std::lround(length_b * std::sqrt(phi) / l0)));
    const double dx = length_b / n;
    for (int i = 0; i < n; ++i) add(Kind::Fluid, x_split + (i + 0.5) * dx, rows[j], rho0 * phi * dx * (hi - lo), phi);
  }
  // The bottom wall, on the l0 lattice, from the inlet threshold less the wall's reach to past the
  // imaginary wall.
  const double x_start = g.x_in - s.inflow_layers * sx - walls.layers * l0;
  const double x_end = g.x_out + (outflow_layers + walls.layers) * l0;
  const int nw = static_cast<int>(std::ceil((x_end - x_start) / l0));
  for (int k = 0; k < walls.layers; ++k)
    for (int i = 0; i <= nw; ++i) add(Kind::Wall, x_start + i * l0, s.z_b - k * l0, rho0 * l0 * l0, 1.0);
  out.domain = Domain{false, x_start, x_start + nw * l0};
  out.reference_speed = std::sqrt(2.0 * gz * g.inflow_depth);
  out.description = fmt::format(
      "open channel over a porous bed: z_b = {:.4g} m, inflow surface {:.4g} m, U_in = {:.4g} m/s through {} rows, "
      "X_1 = {:.4g} m, X_2 = {:.4g} m, X_out = {:.4g} m, measuring zone {:.4g} to {:.4g} m",
      s.z_b, top, g.inflow_velocity, g.rows, g.x_1, g.x_2, g.x_out, g.x_l, g.x_r);
  return out;
}

}  // namespace gs
