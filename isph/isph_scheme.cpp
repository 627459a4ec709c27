#include "isph/isph_scheme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "boundaries/imaginary_wall.hpp"
#include "boundaries/porous_inflow.hpp"
#include "isph/force_rates.hpp"
#include "sim/pair_sweep.hpp"
#include "sim/template_switch.hpp"

namespace gs::isph {

void IsphScheme::initialise(SimState& state) {
  auto& ps = state.particles;
  if (ps.size() == 0) throw std::invalid_argument("isph: no particles");
  // An incompressible fluid keeps its reference density.
  std::fill(ps.rho.begin(), ps.rho.end(), state.fluid.rho0);
  if (params_.pressure_equation == "particle") {
    ppe_ = std::make_unique<ParticlePpe>(params_.ppe);
    sparse_solver_ = make_sparse_solver(params_.linear_solver, params_.petsc_options);
    return;  // no mesh
  }
  const double l0 = state.discretisation.l0;
  const double dx = params_.mesh_spacing > 0.0 ? params_.mesh_spacing : l0;
  const auto [xmin, xmax] = std::minmax_element(ps.x.begin(), ps.x.end());
  const auto [zmin, zmax] = std::minmax_element(ps.z.begin(), ps.z.end());
  // Particles of the initial lattice sit at cell centres (with the default spacing l0): the mesh starts
  // half a spacing before the first particle, so the wall faces lie half a spacing inside the first
  // wall layer.
  const Domain& d = state.domain;
  mesh::Grid grid;
  if (d.periodic_z) {  // periodic both ways: the cells tile both periods
    grid = mesh::cover(d.x_min, d.x_max, d.z_min, d.z_max, dx, true);
    grid.nz = static_cast<int>(std::lround(d.period_z() / grid.dx));
    if (std::abs(grid.nz * grid.dx - d.period_z()) > 1e-9 * d.period_z())
      throw std::invalid_argument(
          "isph: the periodic height is not a whole number of mesh cells of the periodic length");
    grid.periodic_z = true;
  } else if (d.periodic_x) {
    grid = mesh::cover(d.x_min, d.x_max, *zmin - 0.5 * l0, *zmax + 0.5 * l0 + params_.mesh_headroom, dx, true);
  } else {
    grid = mesh::cover(*xmin - 0.5 * l0, *xmax + 0.5 * l0, *zmin - 0.5 * l0, *zmax + 0.5 * l0 + params_.mesh_headroom,
                       dx, false);
  }
  projection_ = std::make_unique<mesh::Projection>(grid);
  solver_ = mesh::make_linear_solver(params_.linear_solver, params_.petsc_options);
  pressure_.assign(grid.cells(), 0.0);
}

void IsphScheme::resize(std::size_t n) {
  for (auto* v : {&ax_, &az_, &us_, &ws_, &drag_, &fluid_volume_, &wall_volume_}) {
    if (n > v->capacity()) v->reserve(n + n / 16);
    v->resize(n);
  }
}

template <class Group>
void IsphScheme::sweep_pairs(SimState& state) {
  const double h = state.discretisation.h;
  Group rates{state.particles, ax_.data(), az_.data(), state.fluid.mu(), 0.01 * h * h};
  if constexpr (Group::with_stress) stress_.attach(rates);
  if constexpr (Group::needs_correction) rates.correction = correction_.view();
  gs::sweep_pairs(state, rates);
}

void IsphScheme::sweep_forces(SimState& state) {
  const auto& ps = state.particles;
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const bool fluid = ps.kind[i] == Kind::Fluid;
    ax_[i] = fluid ? state.fluid.gx : 0.0;
    az_[i] = fluid ? state.fluid.gz : 0.0;
  }
  if (params_.kernel_gradient_correction)
    with_kernel(state.discretisation.kernel, state.discretisation.h,
                [&](const auto& kernel) { correction_.compute(state.neighbours, ps, state.domain, kernel); });
  if (state.turbulence) stress_.begin_sweep(n);  // the stress of this sweep comes from the previous step's gradient
  with_switch(state.turbulence.has_value(), [&](auto stress) {
    with_switch(params_.kernel_gradient_correction, [&](auto corrected) {
      sweep_pairs<ForceRates<decltype(stress)::value, decltype(corrected)::value>>(state);
    });
  });
  if (state.turbulence) stress_.finish_sweep(state);
}

void IsphScheme::set_open_boundaries(const SimState& state) {
  const auto* inflow = state.fixes.find<PorousInflow>();
  const auto* outflow = state.fixes.find<ImaginaryWallOutflow>();
  if (!inflow && !outflow) return;
  const double rho_g = state.fluid.rho0 * std::abs(state.fluid.gz), far = 1e30;
  open_regions_.clear();
  if (inflow)
    open_regions_.push_back(
        {-far, inflow->spec().x_in, inflow->spec().surface, rho_g, inflow->spec().velocity_at(state.time)});
  if (outflow)
    open_regions_.push_back(
        {outflow->spec().x_out, far, outflow->spec().z_b + outflow->wall_height(), rho_g, std::nullopt});
  projection_->set_open_regions(open_regions_);
}

StepInfo IsphScheme::advance(SimState& state) {
  auto& ps = state.particles;
  auto& nl = state.neighbours;
  times_.start();
  if (rebuild_neighbours_if_needed(state)) stress_.permute(nl.last_order());
  const std::size_t n = ps.size();
  resize(n);
  if (state.porous)
    update_porosity_and_drag(state, drag_);
  else
    std::fill(drag_.begin(), drag_.end(), 0.0);
  times_.mark(Phase::Neighbours);

  // 1-2. Forces without pressure at t^n, and the time step.
  sweep_forces(state);
  state.fixes.after_force(state, ax_.data(), az_.data());
  times_.mark(Phase::Rates);
  double umax2 = 0.0, amax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : umax2, amax2)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::Fluid) continue;
    umax2 = std::max(umax2, ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
    amax2 = std::max(amax2, ax_[i] * ax_[i] + az_[i] * az_[i]);
  }
  StepInfo info;
  info.max_accel = std::sqrt(amax2);
  const double dt = state.time_step.dt(state.discretisation.h, std::sqrt(umax2), state.fluid.nu, info.max_accel);

  // 3. Prediction, and the volumes the mesh reads.
  const double rho0 = state.fluid.rho0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    // Inflow dummies are fluid to the mesh, with their prescribed velocity.
    const bool fluid = ps.kind[i] == Kind::Fluid, dummy = ps.kind[i] == Kind::Inflow;
    const double implicit = 1.0 / (1.0 + dt * drag_[i]);
    us_[i] = fluid ? (ps.u[i] + dt * ax_[i]) * implicit : (dummy ? ps.u[i] : 0.0);
    ws_[i] = fluid ? (ps.w[i] + dt * az_[i]) * implicit : 0.0;
    fluid_volume_[i] = fluid || dummy ? ps.m[i] / (rho0 * ps.phi[i]) : 0.0;
    wall_volume_[i] = ps.kind[i] == Kind::Wall ? ps.m[i] / rho0 : 0.0;
  }
  times_.mark(Phase::Integration);

  if (ppe_) {
    project_on_particles(state, dt, info);
    return info;
  }

  // 4. Projection.
  // Clear water needs no porosity or drag on the mesh.
  const bool porous = state.porous.has_value();
  const std::span<const double> phi = porous ? std::span<const double>(ps.phi) : std::span<const double>(),
                                drag = porous ? std::span<const double>(drag_) : std::span<const double>();
  const mesh::ParticleView view{ps.x, ps.z, us_, ws_, fluid_volume_, wall_volume_, phi, drag, nl.smoothing_scale()};
  set_open_boundaries(state);
  const double gamma = params_.volume_relaxation_time > 0.0 ? std::min(1.0, dt / params_.volume_relaxation_time) : 0.0;
  const mesh::PoissonSystem& system =
      projection_->assemble(view, dt, {rho0, gamma, mesh::ProjectionParameters{}.min_theta});
  times_.mark(Phase::MeshTransfer);
  last_solve_ = solver_->solve(system, pressure_);
  times_.mark(Phase::PressureSolve);
  projection_->set_pressure(pressure_);
  times_.mark(Phase::MeshTransfer);

  // 5. Correction at x^n, then the move.
  const mesh::Projection& proj = *projection_;
  double speed2 = 0.0, moved2 = 0.0;
  bool finite = true;
#pragma omp parallel for schedule(static) reduction(max : speed2, moved2) reduction(&& : finite)
  for (std::size_t i = 0; i < n; ++i) {
    const double x = ps.x[i], z = ps.z[i];
    if (ps.kind[i] == Kind::Inflow) {  // prescribed velocity and pressure
      ps.x[i] = x + dt * ps.u[i];
      moved2 = std::max(moved2, dt * dt * ps.u[i] * ps.u[i]);
      continue;
    }
    ps.p[i] = proj.pressure(x, z);
    if (ps.kind[i] != Kind::Fluid) continue;
    const double c = dt / (rho0 * (1.0 + dt * drag_[i]));
    ps.u[i] = us_[i] - c * proj.grad_x(x, z);
    ps.w[i] = ws_[i] - c * proj.grad_z(x, z);
    double xn = x + dt * ps.u[i], zn = z + dt * ps.w[i];
    proj.keep_out_of_walls(x, z, xn, zn, ps.u[i], ps.w[i]);
    moved2 = std::max(moved2, (xn - x) * (xn - x) + (zn - z) * (zn - z));  // after the stop at a wall
    ps.x[i] = state.domain.wrap_x(xn);
    ps.z[i] = state.domain.wrap_z(zn);
    speed2 = std::max(speed2, ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
    finite =
        finite && std::isfinite(ps.u[i]) && std::isfinite(ps.w[i]) && std::isfinite(ps.x[i]) && std::isfinite(ps.z[i]);
  }
  times_.mark(Phase::Integration);
  nl.add_displacement(std::sqrt(moved2));
  info.dt = dt;
  info.max_speed = std::sqrt(speed2);
  info.finite = finite && std::isfinite(dt);
  state.time += dt;
  ++state.step;
  return info;
}

void IsphScheme::project_on_particles(SimState& state, double dt, StepInfo& info) {
  auto& ps = state.particles;
  const std::size_t n = ps.size();
  const double rho0 = state.fluid.rho0;
  // Walls at rest, held up by their pressure: their predicted velocity is dt g (particle_ppe.hpp).
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::Wall) {
      us_[i] = dt * state.fluid.gx;
      ws_[i] = dt * state.fluid.gz;
    }
  // The source sees u* less (1 - feedback) u^n: the divergence this step's forces add, and the given
  // fraction of what the last correction left (docs/model-choices.md). Inflow dummies are fluid to it
  // (u* = u^n = their prescribed velocity).
  const double beta = params_.ppe_divergence_feedback;
  if (beta < 1.0) {
    src_u_.resize(n);
    src_w_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const bool fluid = fluid_like(ps.kind[i]);
      src_u_[i] = us_[i] - (fluid ? (1.0 - beta) * ps.u[i] : 0.0);
      src_w_[i] = ws_[i] - (fluid ? (1.0 - beta) * ps.w[i] : 0.0);
    }
  }
  const SparseSystem& system =
      beta < 1.0 ? ppe_->assemble(state, src_u_, src_w_, drag_, dt) : ppe_->assemble(state, us_, ws_, drag_, dt);
  times_.mark(Phase::MeshTransfer);
  ppe_->gather(ps.p, unknowns_);
  last_solve_ = sparse_solver_->solve(system, unknowns_);
  times_.mark(Phase::PressureSolve);
  ppe_->scatter(state, unknowns_, ps.p);
  ppe_->gradient(state, ps.p, ax_, az_);  // the forces are spent: their arrays take the gradient
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::Fluid) continue;
    const double c = dt / (rho0 * (1.0 + dt * drag_[i]));
    ps.u[i] = us_[i] - c * ax_[i];
    ps.w[i] = ws_[i] - c * az_[i];
  }
  if (params_.wall_stop_distance > 0.0)
    ppe_->stop_at_walls(state, params_.wall_stop_distance * state.discretisation.l0);
  double speed2 = 0.0, moved2 = 0.0;
  bool finite = true;
#pragma omp parallel for schedule(static) reduction(max : speed2, moved2) reduction(&& : finite)
  for (std::size_t i = 0; i < n; ++i) {
    if (!fluid_like(ps.kind[i])) continue;  // dummies move with their prescribed velocity
    const double dx = dt * ps.u[i], dz = dt * ps.w[i];
    ps.x[i] = state.domain.wrap_x(ps.x[i] + dx);
    ps.z[i] = state.domain.wrap_z(ps.z[i] + dz);
    moved2 = std::max(moved2, dx * dx + dz * dz);
    speed2 = std::max(speed2, ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
    finite =
        finite && std::isfinite(ps.u[i]) && std::isfinite(ps.w[i]) && std::isfinite(ps.x[i]) && std::isfinite(ps.z[i]);
  }
  times_.mark(Phase::Integration);
  state.neighbours.add_displacement(std::sqrt(moved2));
  info.dt = dt;
  info.max_speed = std::sqrt(speed2);
  info.finite = finite && std::isfinite(dt);
  state.time += dt;
  ++state.step;
}

namespace {
std::string particle_ppe_description(const Parameters& p) {
  return fmt::format("particle pressure equation ({} source, {} Laplacian{}{}, surface below div r = {:.3g})",
                     p.ppe.higher_order_source ? "higher-order" : "standard",
                     p.ppe.higher_order_laplacian ? "higher-order" : "standard",
                     p.ppe.linear_laplacian ? " corrected for linear fields" : "",
                     p.ppe.error_compensation ? ", error-compensating source" : "", p.ppe.surface_threshold);
}
}  // namespace

std::string IsphScheme::summary() const {
  if (params_.pressure_equation == "particle")
    return fmt::format("isph: projection with the {}, {}", particle_ppe_description(params_),
                       sparse_solver_ ? sparse_solver_->describe() : params_.linear_solver);
  if (!projection_)  // before initialise(): what the case asks for
    return fmt::format("isph: projection on a background mesh of {} cells, {} solver",
                       params_.mesh_spacing > 0.0 ? fmt::format("{:.4g} m", params_.mesh_spacing) : "l0",
                       params_.linear_solver);
  const mesh::Grid& g = projection_->grid();
  return fmt::format(
      "isph: projection on a {} x {} mesh of {:.4g} m cells, {}, volume relaxation over {:.3g} s{}", g.nx, g.nz, g.dx,
      solver_->describe(), params_.volume_relaxation_time,
      params_.kernel_gradient_correction ? ", corrected kernel gradient in the viscous and turbulent terms" : "");
}

std::string IsphScheme::summary_toml() const {
  const std::string correction =
      params_.kernel_gradient_correction
          ? fmt::format("\nkernel_gradient_correction = true\nkernel_correction_fallbacks = {}",
                        correction_.fallbacks())
          : "";
  if (ppe_)
    return fmt::format(
               "pressure_equation = \"particle\"\nppe_source = \"{}\"\nppe_laplacian = \"{}\"\nppe_linear_correction = "
               "{}\n"
               "error_compensation = {}\nlinear_solver = \"{}\"",
               params_.ppe.higher_order_source ? "higher_order" : "standard",
               params_.ppe.higher_order_laplacian ? "higher_order" : "standard", params_.ppe.linear_laplacian,
               params_.ppe.error_compensation, sparse_solver_->name()) +
           correction;
  if (!projection_) return "";
  const mesh::Grid& g = projection_->grid();
  std::string s = fmt::format(
      "mesh_cells = [{}, {}]\nmesh_spacing = {:.6g}\nlinear_solver = \"{}\"\nvolume_relaxation_time = {:.6g}", g.nx,
      g.nz, g.dx, solver_->name(), params_.volume_relaxation_time);
  return s + correction;
}

void IsphScheme::snapshot_fields(const SimState& state, std::vector<io::ScalarField>& fields) {
  if (state.turbulence) stress_.add_snapshot_field(state.particles.size(), fields);
}

void IsphScheme::save(io::CheckpointWriter& w) const {
  io::CheckpointWriter stress = w.section("turbulent_stress");
  stress_.save(stress);
  w.reals("mesh_pressure", pressure_);
}

void IsphScheme::load(const io::CheckpointReader& r) {
  stress_.load(r.section("turbulent_stress"));
  std::vector<double> p = r.reals("mesh_pressure");
  if (p.size() != pressure_.size())
    throw std::runtime_error(fmt::format("{}: the checkpoint's mesh has {} cells, this case's {}", r.path().string(),
                                         p.size(), pressure_.size()));
  pressure_ = std::move(p);
}

std::size_t IsphScheme::bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&ax_, &az_, &us_, &ws_, &drag_, &fluid_volume_, &wall_volume_, &pressure_})
    b += v->capacity() * sizeof(double);
  b += unknowns_.capacity() * sizeof(double) + (ppe_ ? ppe_->bytes() : 0);
  return b + stress_.bytes() + correction_.bytes() + (projection_ ? projection_->bytes() : 0);
}

}  // namespace gs::isph
