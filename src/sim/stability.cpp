#include "sim/stability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gs {

namespace {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Fluid:
      return "fluid";
    case Kind::Wall:
      return "wall";
    case Kind::Inflow:
      return "inflow";
    case Kind::Removed:
      break;
  }
  return "removed";
}

std::string particle(const ParticleSet& ps, std::size_t i) {
  return fmt::format("{} particle {} at (x, z) = ({:.6g}, {:.6g}) m", kind_name(ps.kind[i]), i, ps.x[i], ps.z[i]);
}

bool finite(const ParticleSet& ps, std::size_t i) {
  return std::isfinite(ps.x[i]) && std::isfinite(ps.z[i]) && std::isfinite(ps.u[i]) && std::isfinite(ps.w[i]) &&
         std::isfinite(ps.rho[i]) && std::isfinite(ps.p[i]);
}

// The fluid particle of largest speed (the first of them), or n when there is no fluid.
std::size_t fastest_fluid(const ParticleSet& ps) {
  std::size_t best = ps.size();
  double best2 = -1.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::Fluid) continue;
    const double s2 = ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i];
    if (s2 > best2) {
      best2 = s2;
      best = i;
    }
  }
  return best;
}

std::string fastest(const ParticleSet& ps) {
  const std::size_t i = fastest_fluid(ps);
  if (i == ps.size()) return "no fluid particle is left";
  return fmt::format("the fastest is {}, at {:.4g} m/s", particle(ps, i), std::hypot(ps.u[i], ps.w[i]));
}

std::string non_finite(const ParticleSet& ps, std::size_t i) {
  std::string quantity;
  if (!std::isfinite(ps.x[i]) || !std::isfinite(ps.z[i]))
    quantity = "position";
  else if (!std::isfinite(ps.u[i]) || !std::isfinite(ps.w[i]))
    quantity = fmt::format("velocity (u, w) = ({}, {}) m/s", ps.u[i], ps.w[i]);
  else if (!std::isfinite(ps.rho[i]))
    quantity = fmt::format("density rho = {} kg/m^3", ps.rho[i]);
  else
    quantity = fmt::format("pressure p = {} Pa", ps.p[i]);
  return fmt::format("{} has a non-finite {}", particle(ps, i), quantity);
}

}  // namespace

double mechanical_energy(const SimState& s) {
  const auto& ps = s.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::Fluid)
      e += ps.m[i] * (0.5 * (ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]) - (s.fluid.gx * ps.x[i] + s.fluid.gz * ps.z[i]));
  return e;
}

StabilityGuard::StabilityGuard(const SimState& set_up, StabilityLimits limits) : limits_(limits) {
  const auto& ps = set_up.particles;
  if (ps.size() == 0) return;
  const auto [x_min, x_max] = std::minmax_element(ps.x.begin(), ps.x.end());
  const auto [z_min, z_max] = std::minmax_element(ps.z.begin(), ps.z.end());
  const double h = set_up.discretisation.h;
  const double width = *x_max - *x_min, height = *z_max - *z_min;
  x_lo_ = *x_min - 0.1 * width - 10.0 * h;
  x_hi_ = *x_max + 0.1 * width + 10.0 * h;
  z_lo_ = *z_min - 0.1 * height - 10.0 * h;
  z_hi_ = *z_max + std::max(width, height) + 10.0 * h;
  constexpr double unbounded = std::numeric_limits<double>::infinity();
  if (set_up.domain.periodic_x) {
    x_lo_ = -unbounded;
    x_hi_ = unbounded;
  }
  if (set_up.domain.periodic_z) {
    z_lo_ = -unbounded;
    z_hi_ = unbounded;
  }
  std::vector<OpenBoundary> open;
  set_up.fixes.open_boundaries(set_up, open);
  closed_ = open.empty() && !set_up.domain.periodic_x && !set_up.domain.periodic_z;
  if (!closed_ || limits_.max_energy_growth <= 0.0) return;
  start_energy_ = mechanical_energy(set_up);
  double lowest = unbounded;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::Fluid) lowest = std::min(lowest, ps.z[i]);
  const double g = set_up.fluid.g_magnitude();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::Fluid)
      energy_scale_ += ps.m[i] * (0.5 * (ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]) + g * (ps.z[i] - lowest));
}

std::optional<std::string> StabilityGuard::check(const SimState& state, const StepInfo& info) {
  if (!std::isfinite(info.dt)) return fmt::format("the time step is not finite (dt = {})", info.dt);
  const auto& ps = state.particles;
  const std::size_t n = ps.size();
  const double rho0 = state.fluid.rho0, limit = limits_.max_density_variation;
  // The scheme's maximum tells whether any particle is beyond the limit (the negation catches NaN).
  const bool density = limit > 0.0 && !(info.max_density_variation <= limit);
  std::size_t first_non_finite = n, first_outside = n, first_dense = n;
#pragma omp parallel for schedule(static) reduction(min : first_non_finite, first_outside, first_dense)
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(ps, i)) {
      first_non_finite = std::min(first_non_finite, i);
      continue;
    }
    if (ps.kind[i] != Kind::Fluid) continue;
    if (ps.x[i] < x_lo_ || ps.x[i] > x_hi_ || ps.z[i] < z_lo_ || ps.z[i] > z_hi_)
      first_outside = std::min(first_outside, i);
    if (density && std::abs(ps.rho[i] / rho0 - 1.0) > limit) first_dense = std::min(first_dense, i);
  }
  if (first_non_finite < n) return non_finite(ps, first_non_finite);
  if (first_outside < n) {
    std::string box;
    if (std::isfinite(x_lo_)) box = fmt::format("x in [{:.6g}, {:.6g}] m", x_lo_, x_hi_);
    if (std::isfinite(z_lo_)) box += fmt::format("{}z in [{:.6g}, {:.6g}] m", box.empty() ? "" : ", ", z_lo_, z_hi_);
    return fmt::format("{} has left the domain ({}: the box of the set-up's particles, enlarged)",
                       particle(ps, first_outside), box);
  }
  if (first_dense < n)
    return fmt::format(
        "{} has a density variation |rho/rho0 - 1| = {:.3g}, above numerics.max_density_variation = {:g}",
        particle(ps, first_dense), std::abs(ps.rho[first_dense] / rho0 - 1.0), limit);
  if (closed_ && limits_.max_energy_growth > 0.0 && energy_scale_ > 0.0) {
    const double rise = mechanical_energy(state) - start_energy_;
    if (!(rise <= limits_.max_energy_growth * energy_scale_))
      return fmt::format(
          "the mechanical energy of the closed tank rose by {:.3g} J/m, {:.3g} of the fluid's energy above its lowest "
          "level at the start ({:.4g} J/m; numerics.max_energy_growth = {:g}); {}",
          rise, rise / energy_scale_, energy_scale_, limits_.max_energy_growth, fastest(ps));
  }
  if (first_dt_ == 0.0) first_dt_ = info.dt;
  if (info.dt < limits_.min_time_step_fraction * first_dt_)
    return fmt::format(
        "the time step fell to {:.3g} s, below {:g} of the first step's {:.3g} s (largest density variation {:.3g} "
        "%); {}",
        info.dt, limits_.min_time_step_fraction, first_dt_, 100.0 * info.max_density_variation, fastest(ps));
  return std::nullopt;
}

}  // namespace gs
