#include "sim/step_driver.hpp"

#include <algorithm>
#include <cmath>

#include "closures/porosity_update.hpp"

namespace gs {

void StepDriver::initialise(SimState& state) {
  state.fixes.setup(state);
  scheme_.initialise(state, ctx_);
}

StepInfo StepDriver::step(SimState& state) {
  auto& ps = state.particles;
  ctx_.times.start();
  if (rebuild_neighbours_if_needed(state)) {
    const std::vector<std::uint32_t>& order = state.neighbours.last_order();
    ctx_.stress.permute(order, state.neighbours.scratch());
    scheme_.reordered(order);
  }
  const std::size_t n = ps.size();
  ctx_.resize(n);
  if (state.porous)
    update_porosity_and_drag(ps, *state.porous, ctx_.drag);
  else
    std::fill(ctx_.drag.begin(), ctx_.drag.end(), 0.0);
  state.fixes.open_boundaries(state, ctx_.open_boundaries);
  ctx_.times.mark(Phase::Neighbours);
  scheme_.begin_step(state, ctx_);

  StepInfo info;
  double dt = 0.0, moved = 0.0;
  for (int stage = 0; stage < scheme_.stages(); ++stage) {
    scheme_.forces(state, ctx_, stage);
    state.fixes.after_force(state, ctx_.ax.data(), ctx_.az.data());
    ctx_.times.mark(Phase::Rates);
    if (stage == 0) {
      double umax2 = 0.0, amax2 = 0.0;
      const double *ax = ctx_.ax.data(), *az = ctx_.az.data();
#pragma omp parallel for schedule(static) reduction(max : umax2, amax2)
      for (std::size_t i = 0; i < n; ++i) {
        if (ps.kind[i] != Kind::Fluid) continue;
        umax2 = std::max(umax2, ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
        amax2 = std::max(amax2, ax[i] * ax[i] + az[i] * az[i]);
      }
      info.max_accel = std::sqrt(amax2);
      dt = state.time_step.dt(state.discretisation.h, scheme_.signal_speed(std::sqrt(umax2)), state.fluid.nu,
                              info.max_accel);
    }
    moved += scheme_.integrate(state, ctx_, stage, dt);
  }

  double speed2 = 0.0, drho_max = 0.0, drho_wall_max = 0.0;
  bool finite = std::isfinite(dt);
  const double rho_ref = state.fluid.rho0;
  const std::size_t m = ps.size();
#pragma omp parallel for schedule(static) reduction(max : speed2, drho_max, drho_wall_max) reduction(&& : finite)
  for (std::size_t i = 0; i < m; ++i) {
    if (ps.kind[i] == Kind::Inflow) continue;  // prescribed
    finite = finite && std::isfinite(ps.rho[i]);
    if (ps.kind[i] == Kind::Wall) drho_wall_max = std::max(drho_wall_max, std::abs(ps.rho[i] / rho_ref - 1.0));
    if (ps.kind[i] != Kind::Fluid) continue;
    speed2 = std::max(speed2, ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
    drho_max = std::max(drho_max, std::abs(ps.rho[i] / rho_ref - 1.0));
    finite =
        finite && std::isfinite(ps.u[i]) && std::isfinite(ps.w[i]) && std::isfinite(ps.x[i]) && std::isfinite(ps.z[i]);
  }
  state.neighbours.add_displacement(moved);
  info.dt = dt;
  info.max_speed = std::sqrt(speed2);
  info.max_density_variation = drho_max;
  info.max_wall_density_variation = drho_wall_max;
  info.finite = finite;
  state.time += dt;
  ++state.step;
  state.fixes.end_of_step(state);
  return info;
}

std::size_t StepDriver::bytes_per_particle(const SimState& state) const {
  const std::size_t n = state.particles.size();
  if (n == 0) return 0;
  const std::size_t particles = n * (8 * sizeof(double) + sizeof(Kind) + sizeof(std::uint32_t));
  return (particles + state.neighbours.bytes() + bytes()) / n;
}

void StepDriver::snapshot_fields(const SimState& state, std::vector<io::ScalarField>& fields) {
  if (state.turbulence) ctx_.stress.add_snapshot_field(state.particles.size(), fields);
  scheme_.snapshot_fields(state, fields);
}

void StepDriver::save(io::CheckpointWriter& w) const {
  io::CheckpointWriter stress = w.section("turbulent_stress");
  ctx_.stress.save(stress);
  scheme_.save(w);
}

void StepDriver::load(const io::CheckpointReader& r) {
  ctx_.stress.load(r.section("turbulent_stress"));
  scheme_.load(r);
}

}  // namespace gs
