#include "wcsph/wcsph_scheme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/pair_sweep.hpp"
#include "sim/template_switch.hpp"
#include "wcsph/imaginary_wall_force.hpp"
#include "wcsph/outlet_wall_pressure.hpp"
#include "wcsph/rates.hpp"

namespace gs::wcsph {

void WcsphScheme::initialise(SimState& state, StepContext& ctx) {
  (void)ctx;
  if (!(params_.c0 > 0.0)) throw std::invalid_argument("wcsph: speed of sound must be positive");
  eos_ = {params_.c0, state.fluid.rho0};
  // The case set-up gives hydrostatic pressure; Eq. (3) turns it into the matching density.
  auto& ps = state.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) ps.rho[i] = eos_.density(ps.p[i]);
  rates_preset_ = false;
}

void WcsphScheme::apply_eos(ParticleSet& ps, std::size_t i) const {
  if (ps.kind[i] == Kind::Inflow) return;  // prescribed pressure and density
  if (params_.clamp_wall_density && ps.kind[i] == Kind::Wall && ps.rho[i] < eos_.rho0) ps.rho[i] = eos_.rho0;
  ps.p[i] = eos_.pressure(ps.rho[i]);
}

void WcsphScheme::update_pressure(ParticleSet& ps) const {
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) apply_eos(ps, i);
}

void WcsphScheme::resize(std::size_t n) {
  if (drho_.size() != n) rates_preset_ = false;
  for (auto* v : {&drho_, &x0_, &z0_, &u0_, &w0_, &rho0_}) {
    if (n > v->capacity()) v->reserve(n + n / 16);
    v->resize(n);
  }
}

void WcsphScheme::reordered(const std::vector<std::uint32_t>& order) {
  (void)order;
  rates_preset_ = false;  // the preset rates belong to the old order
}

void WcsphScheme::preset_rates(const SimState& state, StepContext& ctx, std::size_t i) {
  const bool fluid = state.particles.kind[i] == Kind::Fluid;
  drho_[i] = 0.0;
  ctx.ax[i] = fluid ? state.fluid.gx : 0.0;
  ctx.az[i] = fluid ? state.fluid.gz : 0.0;
}

template <class Group>
void WcsphScheme::sweep_pairs(SimState& state, StepContext& ctx) {
  const double h = state.discretisation.h;
  Group rates{state.particles, drho_.data(), ctx.ax.data(), ctx.az.data(), state.fluid.mu(), 0.01 * h * h};
  if (params_.hydrostatic_split_level) rates.pressure = p_pair_.data();
  if constexpr (Group::density_diffusion) {
    rates.delta_h_c0 = params_.density_diffusion * h * params_.c0;
    rates.diffused_density = rho_diff_.data();
  }
  if constexpr (Group::with_stress) ctx.stress.attach(rates);
  if constexpr (Group::needs_correction) rates.correction = correction_.view();
  gs::sweep_pairs(state, rates);
}

void WcsphScheme::begin_step(SimState& state, StepContext& ctx) {
  (void)ctx;
  resize(state.particles.size());
  if (params_.shepard_interval > 0 && state.step > 0 && state.step % params_.shepard_interval == 0) {
    with_kernel(state.discretisation.kernel, state.discretisation.h,
                [&](const auto& kernel) { shepard_.apply(state.neighbours, state.particles, state.domain, kernel); });
    update_pressure(state.particles);
  }
  ctx.times.mark(Phase::DensityFilter);
}

void WcsphScheme::forces(SimState& state, StepContext& ctx, int stage) {
  (void)stage;
  auto& ps = state.particles;
  if (!rates_preset_) {
    const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) preset_rates(state, ctx, i);
  }
  const bool vertical = state.porous && state.porous->vertical_skeleton_force();
  prepare_pair_fields(state);
  if (params_.needs_correction())
    with_kernel(state.discretisation.kernel, state.discretisation.h,
                [&](const auto& kernel) { correction_.compute(state.neighbours, ps, state.domain, kernel); });
  // The stress of this sweep comes from the gradient of the previous one (half a step earlier).
  if (state.turbulence) ctx.stress.begin_sweep(ps.size());
  with_variant<Turbulence::Laminar, Turbulence::SubParticleStress>(state.turbulence.has_value(), [&](auto t) {
    with_variant<KernelGradient::Plain, KernelGradient::Corrected>(params_.kernel_gradient_correction, [&](auto g) {
      with_variant<DensityDiffusion::Off, DensityDiffusion::Delta>(params_.density_diffusion > 0.0, [&](auto d) {
        constexpr Turbulence T = decltype(t)::value;
        constexpr KernelGradient G = decltype(g)::value;
        constexpr DensityDiffusion D = decltype(d)::value;
        if (params_.corrected_pressure_gradient)
          sweep_pairs<Rates<T, SkeletonForce::AsPrinted, G, PressureGradient::Consistent, D>>(state, ctx);
        else
          with_variant<SkeletonForce::AsPrinted, SkeletonForce::Vertical>(vertical, [&](auto s) {
            sweep_pairs<Rates<T, decltype(s)::value, G, PressureGradient::Symmetric, D>>(state, ctx);
          });
      });
    });
  });
  if (state.turbulence) ctx.stress.finish_sweep(ps, *state.turbulence);
  if (params_.hydrostatic_split_level) add_hydrostatic_force(state, ctx);
  for (const OpenBoundary& b : ctx.open_boundaries)
    if (b.is(OpenBoundaryKind::HydrostaticPressure)) {
      add_imaginary_wall_force(state, b, ctx.ax.data(), ctx.az.data());
      set_outlet_wall_pressure(state, b, eos_, drho_.data());
    }
  rates_preset_ = false;
}

HydrostaticSplit WcsphScheme::split(const SimState& state) const {
  return {*params_.hydrostatic_split_level, HydrostaticSplit::ramp_width(state.discretisation.h),
          state.fluid.rho0 * std::abs(state.fluid.gz)};
}

void WcsphScheme::prepare_pair_fields(const SimState& state) {
  const auto& ps = state.particles;
  const std::size_t n = ps.size();
  if (params_.hydrostatic_split_level) {
    const HydrostaticSplit hs = split(state);
    p_pair_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) p_pair_[i] = ps.p[i] - hs.pressure(ps.z[i]);
  }
  if (params_.density_diffusion > 0.0) {
    // rho less the linear hydrostatic density rho0 + rho0 |g_z| (z_ref - z) / c0^2; z_ref drops out of
    // the differences, and a linear profile has no Laplacian to diffuse.
    const double slope = state.fluid.rho0 * std::abs(state.fluid.gz) / (params_.c0 * params_.c0);
    rho_diff_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) rho_diff_[i] = ps.rho[i] + slope * ps.z[i];
  }
}

void WcsphScheme::add_hydrostatic_force(const SimState& state, StepContext& ctx) {
  const auto& ps = state.particles;
  const std::size_t n = ps.size();
  const HydrostaticSplit hs = split(state);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::Fluid) ctx.az[i] += hs.lift(ps.z[i]) / ps.rho[i];
}

double WcsphScheme::integrate(SimState& state, StepContext& ctx, int stage, double dt) {
  auto& ps = state.particles;
  const std::size_t n = ps.size();
  const bool porous = state.porous.has_value();
  const double half = 0.5 * dt;
  const double *ax = ctx.ax.data(), *az = ctx.az.data(), *drag = ctx.drag.data();
  if (stage == 0) {  // predictor: half a step with the rates at t^n
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      x0_[i] = ps.x[i];
      z0_[i] = ps.z[i];
      u0_[i] = ps.u[i];
      w0_[i] = ps.w[i];
      rho0_[i] = ps.rho[i];
      if (ps.kind[i] == Kind::Inflow) {
        ps.x[i] += half * ps.u[i];  // prescribed velocity, pressure and density
      } else {
        ps.rho[i] += half * drho_[i];
        apply_eos(ps, i);
      }
      if (ps.kind[i] == Kind::Fluid) {
        const double k = porous ? 1.0 / (1.0 + half * drag[i]) : 1.0;
        ps.x[i] += half * ps.u[i];
        ps.z[i] += half * ps.w[i];
        ps.u[i] = (ps.u[i] + half * ax[i]) * k;
        ps.w[i] = (ps.w[i] + half * az[i]) * k;
      }
      preset_rates(state, ctx, i);
    }
    rates_preset_ = true;
    ctx.times.mark(Phase::Integration);
    return 0.0;
  }
  // Corrector: f^{n+1} = 2 f^{n+1/2} - f^n for every integrated field f, with the rates at t^{n+1/2}.
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] == Kind::Inflow) {
      ps.x[i] = x0_[i] + dt * u0_[i];
      moved2 = std::max(moved2, u0_[i] * u0_[i]);
      preset_rates(state, ctx, i);
      continue;
    }
    ps.rho[i] = rho0_[i] + dt * drho_[i];
    apply_eos(ps, i);
    if (ps.kind[i] == Kind::Fluid) {
      const double k = porous ? 1.0 / (1.0 + half * drag[i]) : 1.0;
      const double uh = (u0_[i] + half * ax[i]) * k, wh = (w0_[i] + half * az[i]) * k;
      ps.x[i] = state.domain.wrap_x(x0_[i] + dt * uh);
      ps.z[i] = state.domain.wrap_z(z0_[i] + dt * wh);
      ps.u[i] = porous ? 2.0 * uh - u0_[i] : u0_[i] + dt * ax[i];
      ps.w[i] = porous ? 2.0 * wh - w0_[i] : w0_[i] + dt * az[i];
      moved2 = std::max(moved2, std::max(uh * uh + wh * wh, 0.25 * (u0_[i] * u0_[i] + w0_[i] * w0_[i])));
    }
    preset_rates(state, ctx, i);
  }
  rates_preset_ = true;
  ctx.times.mark(Phase::Integration);
  return dt * std::sqrt(moved2);
}

std::string WcsphScheme::summary() const {
  std::string s =
      fmt::format("wcsph: c0 = {:.4g} m/s, Shepard filter every {} steps", params_.c0, params_.shepard_interval);
  if (params_.hydrostatic_split_level)
    s += fmt::format(", hydrostatic split below z = {:.4g} m", *params_.hydrostatic_split_level);
  if (params_.density_diffusion > 0.0)
    s += fmt::format(", density diffusion delta = {:.3g}", params_.density_diffusion);
  if (params_.kernel_gradient_correction) s += ", corrected kernel gradient in the viscous and turbulent terms";
  if (params_.corrected_pressure_gradient) s += ", Taylor-series-consistent pressure gradient";
  return s;
}

std::string WcsphScheme::summary_toml() const {
  std::string s = fmt::format("sound_speed = {:.6g}\nshepard_interval = {}\ndensity_diffusion = {:.6g}", params_.c0,
                              params_.shepard_interval, params_.density_diffusion);
  if (params_.hydrostatic_split_level)
    s += fmt::format("\nhydrostatic_split_level = {:.6g}", *params_.hydrostatic_split_level);
  if (params_.kernel_gradient_correction) s += "\nkernel_gradient_correction = true";
  if (params_.corrected_pressure_gradient) s += "\npressure_gradient = \"corrected\"";
  if (params_.needs_correction()) s += fmt::format("\nkernel_correction_fallbacks = {}", correction_.fallbacks());
  if (params_.corrected_pressure_gradient)
    s += fmt::format("\nsymmetric_pressure_particles = {}", correction_.symmetric_pressure());
  return s;
}

void WcsphScheme::load(const io::CheckpointReader& r) {
  (void)r;
  rates_preset_ = false;
}

std::size_t WcsphScheme::bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&drho_, &x0_, &z0_, &u0_, &w0_, &rho0_, &p_pair_, &rho_diff_})
    b += v->capacity() * sizeof(double);
  return b + correction_.bytes();
}

}  // namespace gs::wcsph
