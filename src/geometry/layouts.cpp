#include "geometry/layouts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/tank_walls.hpp"

namespace gs {

bool is_lattice_multiple(double length, double l0) {
  const double n = length / l0;
  const double rounded = std::round(n);
  return rounded >= 1.0 && std::abs(n - rounded) <= 1e-6 * std::max(1.0, n);
}

int lattice_count(double length, double l0, const char* what) {
  if (!is_lattice_multiple(length, l0))
    throw std::invalid_argument(
        fmt::format("{} = {:.6g} m is not a whole number of particle spacings l0 = {:.6g} m", what, length, l0));
  return static_cast<int>(std::round(length / l0));
}

namespace {

// A horizontal wall of a periodic channel with its surface at z_surface: nx particles a row, spaced l0
// from x = l0/2, in layers k l0 beyond the surface (side = -1 below it, +1 above); pressure(z) sets p.
template <class Pressure>
void add_channel_wall(ParticleSet& ps, int nx, const WallSpec& walls, double rho0, double z_surface, int side,
                      Pressure&& pressure) {
  const double l0 = walls.l0;
  for (int k = 0; k < walls.layers; ++k)
    for (int i = 0; i < nx; ++i) {
      const double z = z_surface + side * k * l0;
      ps.add(Kind::Wall, (i + 0.5) * l0, z, rho0 * l0 * l0, rho0);
      ps.p.back() = pressure(z);
    }
}

void check_walls(const WallSpec& walls) {
  if (walls.layers < 1) throw std::invalid_argument("at least one layer of wall particles is needed");
}

}  // namespace

Layout standing_wave_layout(const StandingWaveSpec& s, const WallSpec& walls, const FluidProperties& fluid) {
  check_walls(walls);
  const double l0 = walls.l0, H = s.mean_depth, A = s.amplitude, L = s.tank_length;
  const int nx = lattice_count(L, l0, "geometry.tank_length");
  const int ntz = lattice_count(s.tank_height, l0, "geometry.tank_height");
  const int rows = static_cast<int>(std::floor(H / l0 + 1e-6));
  if (rows < 2)
    throw std::invalid_argument(
        fmt::format("geometry.mean_depth = {:.6g} m holds fewer than 2 rows of particles at l0 = {:.6g} m", H, l0));
  if (A >= 0.5 * H)
    throw std::invalid_argument(
        fmt::format("geometry.wave_amplitude = {:.6g} m is not below half of geometry.mean_depth = {:.6g} m", A, H));
  if (H + A > s.tank_height)
    throw std::invalid_argument(
        fmt::format("geometry.tank_height = {:.6g} m is lower than the crest mean_depth + wave_amplitude = {:.6g} m",
                    s.tank_height, H + A));
  const double g = std::abs(fluid.gz), rho0 = fluid.rho0, k = std::numbers::pi / L;
  auto surface = [&](double x) { return H + A * std::cos(k * std::clamp(x, 0.0, L)); };
  Layout out;
  auto& ps = out.particles;
  ps.reserve(static_cast<std::size_t>(nx) * rows + 2u * walls.layers * (nx + ntz + 2u * walls.layers));
  for (int i = 1; i < nx; ++i) {
    const double x = i * l0, eta = surface(x), dz = eta / (rows + 0.5);
    for (int j = 1; j <= rows; ++j) {
      ps.add(Kind::Fluid, x, j * dz, rho0 * l0 * dz, rho0);
      ps.p.back() = rho0 * g * (eta - j * dz);
    }
  }
  add_tank_walls(ps, nx, ntz, walls, rho0,
                 [&](double x, double z) { return rho0 * g * std::max(0.0, surface(x) - z); });
  out.reference_speed = std::sqrt(2.0 * g * (H + A));
  out.description = fmt::format("standing wave: depth {:.4g} m, amplitude {:.4g} m in a tank {:.4g} m long", H, A, L);
  return out;
}

Layout poiseuille_layout(const PoiseuilleSpec& s, const WallSpec& walls, const FluidProperties& fluid) {
  check_walls(walls);
  const double l0 = walls.l0, L = s.channel_height, rho0 = fluid.rho0;
  const int nx = lattice_count(s.channel_length, l0, "geometry.channel_length");
  const int nz = lattice_count(L, l0, "geometry.channel_height");
  Layout out;
  auto& ps = out.particles;
  for (int i = 0; i < nx; ++i)
    for (int j = 1; j < nz; ++j) ps.add(Kind::Fluid, (i + 0.5) * l0, j * l0, rho0 * l0 * l0, rho0);
  auto none = [](double) { return 0.0; };
  add_channel_wall(ps, nx, walls, rho0, 0.0, -1, none);
  add_channel_wall(ps, nx, walls, rho0, L, +1, none);
  out.domain = Domain{true, 0.0, s.channel_length};
  // Steady centre-line speed F L^2 / (8 nu) of the body-force-driven flow.
  out.reference_speed = std::hypot(fluid.gx, fluid.gz) * L * L / (8.0 * fluid.nu);
  out.description =
      fmt::format("plane Poiseuille flow: channel {:.4g} m high, periodic over {:.4g} m", L, s.channel_length);
  return out;
}

Layout taylor_green_layout(const TaylorGreenSpec& s, double l0, const FluidProperties& fluid) {
  const double L = s.box_length, U = s.speed, rho0 = fluid.rho0, k = 2.0 * std::numbers::pi / L;
  const int n = lattice_count(L, l0, "geometry.box_length");
  Layout out;
  auto& ps = out.particles;
  ps.reserve(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) * l0, z = (j + 0.5) * l0;
      ps.add(Kind::Fluid, x, z, rho0 * l0 * l0, rho0);
      ps.u.back() = -U * std::cos(k * x) * std::sin(k * z);
      ps.w.back() = U * std::sin(k * x) * std::cos(k * z);
      ps.p.back() = -0.25 * rho0 * U * U * (std::cos(2.0 * k * x) + std::cos(2.0 * k * z));
    }
  out.domain = Domain{true, 0.0, L, true, 0.0, L};
  out.reference_speed = U;
  out.description = fmt::format("Taylor-Green vortex: periodic square {:.4g} m, U0 = {:.4g} m/s, Re = {:.4g}", L, U,
                                fluid.nu > 0.0 ? U * L / fluid.nu : 0.0);
  return out;
}

Layout porous_box_layout(const PorousBoxSpec& s, const WallSpec& walls, const FluidProperties& fluid,
                         double reference_speed) {
  check_walls(walls);
  const double l0 = walls.l0, H = s.channel_height, L = s.channel_length, rho0 = fluid.rho0;
  const double spacing = l0 / std::sqrt(s.porosity);
  const int nx = std::max(1, static_cast<int>(std::lround(L / spacing)));
  const int nz = std::max(2, static_cast<int>(std::lround(H / spacing)));
  const double sx = L / nx, sz = H / nz;
  Layout out;
  auto& ps = out.particles;
  for (int i = 0; i < nx; ++i)
    for (int j = 1; j < nz; ++j)
      ps.add(Kind::Fluid, (i + 0.5) * sx, j * sz, rho0 * s.porosity * sx * sz, rho0, s.porosity);
  const int nw = lattice_count(L, l0, "geometry.channel_length");
  auto none = [](double) { return 0.0; };
  add_channel_wall(ps, nw, walls, rho0, 0.0, -1, none);
  add_channel_wall(ps, nw, walls, rho0, H, +1, none);
  out.domain = Domain{true, 0.0, L};
  out.reference_speed = reference_speed;
  out.description =
      fmt::format("porous box: porosity {:.3g}, {:.4g} m high, periodic over {:.4g} m, lattice {:.3g} x {:.3g} mm",
                  s.porosity, H, L, 1e3 * sx, 1e3 * sz);
  return out;
}

Layout uniform_channel_layout(const ChannelSpec& s, const WallSpec& walls, const FluidProperties& fluid,
                              const PorousMedium& bed) {
  check_walls(walls);
  const double l0 = walls.l0, L = s.channel_length, rho0 = fluid.rho0, g = std::abs(fluid.gz);
  Layout out;
  auto& ps = out.particles;
  // Rows from the bottom: each row's spacing from the porosity half a spacing above the previous row.
  std::vector<double> rows;
  double z = s.z_b;
  for (;;) {
    const double dz = l0 / std::sqrt(bed.porosity(z + 0.5 * l0 / std::sqrt(bed.porosity(z))));
    if (z + dz > s.z_ws) break;
    z += dz;
    rows.push_back(z);
  }
  const double surface = rows.empty() ? s.z_ws : rows.back() + 0.5 * l0;  // half a clear-water spacing above
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const double lo = 0.5 * ((j == 0 ? s.z_b : rows[j - 1]) + rows[j]);  // the wall owns up to halfway
    const double hi = j + 1 == rows.size() ? surface : 0.5 * (rows[j] + rows[j + 1]);
    const double phi = bed.porosity(rows[j]);
    const int n = std::max(1, static_cast<int>(std::lround(L * std::sqrt(phi) / l0)));
    const double sx = L / n, sz = hi - lo;
    for (int i = 0; i < n; ++i) {
      ps.add(Kind::Fluid, (i + 0.5) * sx, rows[j], rho0 * phi * sx * sz, rho0, phi);
      ps.p.back() = rho0 * g * (surface - rows[j]);
    }
  }
  const int nw = lattice_count(L, l0, "geometry.channel_length");
  add_channel_wall(ps, nw, walls, rho0, s.z_b, -1, [&](double z) { return rho0 * g * (surface - z); });
  out.domain = Domain{true, 0.0, L};
  out.reference_speed = std::sqrt(2.0 * g * (surface - s.z_b));
  out.description = fmt::format(
      "uniform channel over a porous bed: z_b = {:.4g} m, surface {:.4g} m, {} rows, "
      "periodic over {:.4g} m",
      s.z_b, surface, rows.size(), L);
  return out;
}

}  // namespace gs
