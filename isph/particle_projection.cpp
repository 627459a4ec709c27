#include "isph/particle_projection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gs::isph {

void ParticleProjection::initialise(const SimState& state) {
  (void)state;
  solver_ = make_sparse_solver(params_.linear_solver, params_.petsc_options);
}

double ParticleProjection::project(SimState& state, StepContext& ctx, Prediction& pr, double dt) {
  auto& ps = state.particles;
  const std::size_t n = ps.size();
  const double rho0 = state.fluid.rho0;
  // Walls at rest, held up by their pressure: their predicted velocity is dt g (particle_ppe.hpp).
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::Wall) {
      pr.us[i] = dt * state.fluid.gx;
      pr.ws[i] = dt * state.fluid.gz;
    }
  // The source sees u* less (1 - feedback) u^n: the divergence this step's forces add, and the given
  // fraction of what the last correction left (docs/model-choices.md). Inflow dummies are fluid to it
  // (u* = u^n = their prescribed velocity).
  const double beta = params_.divergence_feedback;
  if (beta < 1.0) {
    src_u_.resize(n);
    src_w_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const bool fluid = fluid_like(ps.kind[i]);
      src_u_[i] = pr.us[i] - (fluid ? (1.0 - beta) * ps.u[i] : 0.0);
      src_w_[i] = pr.ws[i] - (fluid ? (1.0 - beta) * ps.w[i] : 0.0);
    }
  }
  const ImaginaryLattice* wall = nullptr;
  for (const OpenBoundary& b : ctx.open_boundaries)
    if (b.is(OpenBoundaryKind::HydrostaticPressure)) wall = &b.lattice;
  const SparseSystem& system = beta < 1.0 ? ppe_.assemble(state, src_u_, src_w_, ctx.drag, dt, wall)
                                          : ppe_.assemble(state, pr.us, pr.ws, ctx.drag, dt, wall);
  ctx.times.mark(Phase::MeshTransfer);
  ppe_.gather(ps.p, unknowns_);
  last_solve_ = solver_->solve(system, unknowns_);
  ctx.times.mark(Phase::PressureSolve);
  ppe_.scatter(state, unknowns_, ps.p);
  ppe_.gradient(state, ps.p, ctx.ax, ctx.az);  // the forces are spent: their arrays take the gradient
  const double* K = ctx.drag.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::Fluid) continue;
    const double c = dt / (rho0 * (1.0 + dt * K[i]));
    ps.u[i] = pr.us[i] - c * ctx.ax[i];
    ps.w[i] = pr.ws[i] - c * ctx.az[i];
  }
  if (params_.wall_stop_distance > 0.0) ppe_.stop_at_walls(state, params_.wall_stop_distance * state.discretisation.l0);
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (std::size_t i = 0; i < n; ++i) {
    if (!fluid_like(ps.kind[i])) continue;  // walls stay; dummies move with their prescribed velocity
    const double dx = dt * ps.u[i], dz = dt * ps.w[i];
    ps.x[i] = state.domain.wrap_x(ps.x[i] + dx);
    ps.z[i] = state.domain.wrap_z(ps.z[i] + dz);
    moved2 = std::max(moved2, dx * dx + dz * dz);
  }
  ctx.times.mark(Phase::Integration);
  return std::sqrt(moved2);
}

std::string ParticleProjection::summary() const {
  const PpeOptions& o = params_.ppe;
  return fmt::format(
      "projection with the particle pressure equation ({} source, {} Laplacian{}{}, surface below div r = {:.3g}), "
      "{}",
      o.higher_order_source ? "higher-order" : "standard", o.higher_order_laplacian ? "higher-order" : "standard",
      o.linear_laplacian ? " corrected for linear fields" : "", o.error_compensation ? ", error-compensating source" : "",
      o.surface_threshold, solver_ ? solver_->describe() : params_.linear_solver);
}

std::string ParticleProjection::summary_toml() const {
  const PpeOptions& o = params_.ppe;
  return fmt::format(
      "pressure_equation = \"particle\"\nppe_source = \"{}\"\nppe_laplacian = \"{}\"\nppe_linear_correction = {}\n"
      "error_compensation = {}\nlinear_solver = \"{}\"",
      o.higher_order_source ? "higher_order" : "standard", o.higher_order_laplacian ? "higher_order" : "standard",
      o.linear_laplacian, o.error_compensation, solver_ ? solver_->name() : params_.linear_solver);
}

std::size_t ParticleProjection::bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&unknowns_, &src_u_, &src_w_}) b += v->capacity() * sizeof(double);
  return b + ppe_.bytes();
}

}  // namespace gs::isph
