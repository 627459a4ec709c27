#include "isph/projection_scheme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "isph/force_rates.hpp"
#include "sim/pair_sweep.hpp"
#include "sim/template_switch.hpp"

namespace gs::isph {

void ProjectionScheme::initialise(SimState& state, StepContext& ctx) {
  (void)ctx;
  auto& ps = state.particles;
  if (ps.size() == 0) throw std::invalid_argument("isph: no particles");
  // An incompressible fluid keeps its reference density.
  std::fill(ps.rho.begin(), ps.rho.end(), state.fluid.rho0);
  projection_->initialise(state);
}

void ProjectionScheme::resize(std::size_t n) {
  for (auto* v : {&us_, &ws_, &fluid_volume_, &wall_volume_}) {
    if (n > v->capacity()) v->reserve(n + n / 16);
    v->resize(n);
  }
}

template <class Group>
void ProjectionScheme::sweep_pairs(SimState& state, StepContext& ctx) {
  const double h = state.discretisation.h;
  Group rates{state.particles, ctx.ax.data(), ctx.az.data(), state.fluid.mu(), 0.01 * h * h};
  if constexpr (Group::with_stress) ctx.stress.attach(rates);
  if constexpr (Group::needs_correction) rates.correction = correction_.view();
  gs::sweep_pairs(state, rates);
}

void ProjectionScheme::forces(SimState& state, StepContext& ctx, int stage) {
  (void)stage;
  const auto& ps = state.particles;
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const bool fluid = ps.kind[i] == Kind::Fluid;
    ctx.ax[i] = fluid ? state.fluid.gx : 0.0;
    ctx.az[i] = fluid ? state.fluid.gz : 0.0;
  }
  if (gradient_.on)
    with_kernel(state.discretisation.kernel, state.discretisation.h,
                [&](const auto& kernel) { correction_.compute(state.neighbours, ps, state.domain, kernel); });
  if (state.turbulence) ctx.stress.begin_sweep(n);  // the stress of this sweep comes from the previous step's gradient
  with_variant<Turbulence::Laminar, Turbulence::SubParticleStress>(state.turbulence.has_value(), [&](auto t) {
    with_variant<KernelGradient::Plain, KernelGradient::Corrected>(
        gradient_.on, [&](auto g) { sweep_pairs<ForceRates<decltype(t)::value, decltype(g)::value>>(state, ctx); });
  });
  if (state.turbulence) ctx.stress.finish_sweep(ps, *state.turbulence);
}

double ProjectionScheme::integrate(SimState& state, StepContext& ctx, int stage, double dt) {
  (void)stage;
  const auto& ps = state.particles;
  const std::size_t n = ps.size();
  resize(n);
  const double rho0 = state.fluid.rho0;
  const double *ax = ctx.ax.data(), *az = ctx.az.data(), *K = ctx.drag.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    // Inflow dummies are fluid to the pressure equation, with their prescribed velocity.
    const bool fluid = ps.kind[i] == Kind::Fluid, dummy = ps.kind[i] == Kind::Inflow;
    const double implicit = 1.0 / (1.0 + dt * K[i]);
    us_[i] = fluid ? (ps.u[i] + dt * ax[i]) * implicit : (dummy ? ps.u[i] : 0.0);
    ws_[i] = fluid ? (ps.w[i] + dt * az[i]) * implicit : 0.0;
    fluid_volume_[i] = fluid || dummy ? ps.m[i] / (rho0 * ps.phi[i]) : 0.0;
    wall_volume_[i] = ps.kind[i] == Kind::Wall ? ps.m[i] / rho0 : 0.0;
  }
  ctx.times.mark(Phase::Integration);
  Prediction prediction{us_, ws_, fluid_volume_, wall_volume_};
  return projection_->project(state, ctx, prediction, dt);
}

namespace {
constexpr const char* corrected_terms = ", corrected kernel gradient in the viscous and turbulent terms";
}

std::string ProjectionScheme::summary() const {
  return fmt::format("isph: {}{}", projection_->summary(), gradient_.on ? corrected_terms : "");
}

std::string ProjectionScheme::summary_toml() const {
  std::string s = projection_->summary_toml();
  if (gradient_.on)
    s += fmt::format("\nkernel_gradient_correction = true\nkernel_correction_fallbacks = {}", correction_.fallbacks());
  return s;
}

std::size_t ProjectionScheme::bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&us_, &ws_, &fluid_volume_, &wall_volume_}) b += v->capacity() * sizeof(double);
  return b + correction_.bytes() + projection_->bytes();
}

}  // namespace gs::isph
