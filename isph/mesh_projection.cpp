#include "isph/mesh_projection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gs::isph {

void MeshProjection::initialise(const SimState& state) {
  const auto& ps = state.particles;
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

void MeshProjection::set_open_regions(const SimState& state, const StepContext& ctx) {
  if (ctx.open_boundaries.empty()) return;
  const double rho_g = state.fluid.rho0 * std::abs(state.fluid.gz), far = 1e30;
  open_regions_.clear();
  for (const OpenBoundary& b : ctx.open_boundaries) {
    if (b.is(OpenBoundaryKind::PrescribedVelocity))
      open_regions_.push_back({-far, b.line, b.surface, rho_g, b.velocity});
    else
      open_regions_.push_back({b.line, far, b.surface, rho_g, std::nullopt});
  }
  projection_->set_open_regions(open_regions_);
}

double MeshProjection::project(SimState& state, StepContext& ctx, Prediction& pr, double dt) {
  auto& ps = state.particles;
  const std::size_t n = ps.size();
  const double rho0 = state.fluid.rho0;
  // Clear water needs no porosity or drag on the mesh.
  const bool porous = state.porous.has_value();
  const std::span<const double> phi = porous ? std::span<const double>(ps.phi) : std::span<const double>(),
                                drag = porous ? std::span<const double>(ctx.drag) : std::span<const double>();
  const mesh::ParticleView view{ps.x,           ps.z,           pr.us, pr.ws, pr.fluid_volume,
                                pr.wall_volume, phi,            drag,  state.neighbours.smoothing_scale()};
  set_open_regions(state, ctx);
  const double gamma = params_.volume_relaxation_time > 0.0 ? std::min(1.0, dt / params_.volume_relaxation_time) : 0.0;
  const mesh::PoissonSystem& system =
      projection_->assemble(view, dt, {rho0, gamma, mesh::ProjectionParameters{}.min_theta});
  ctx.times.mark(Phase::MeshTransfer);
  last_solve_ = solver_->solve(system, pressure_);
  ctx.times.mark(Phase::PressureSolve);
  projection_->set_pressure(pressure_);
  ctx.times.mark(Phase::MeshTransfer);

  // Correction at x^n, then the move.
  const mesh::Projection& proj = *projection_;
  const double* K = ctx.drag.data();
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (std::size_t i = 0; i < n; ++i) {
    const double x = ps.x[i], z = ps.z[i];
    if (ps.kind[i] == Kind::Inflow) {  // prescribed velocity and pressure
      ps.x[i] = x + dt * ps.u[i];
      moved2 = std::max(moved2, dt * dt * ps.u[i] * ps.u[i]);
      continue;
    }
    ps.p[i] = proj.pressure(x, z);
    if (ps.kind[i] != Kind::Fluid) continue;
    const double c = dt / (rho0 * (1.0 + dt * K[i]));
    ps.u[i] = pr.us[i] - c * proj.grad_x(x, z);
    ps.w[i] = pr.ws[i] - c * proj.grad_z(x, z);
    double xn = x + dt * ps.u[i], zn = z + dt * ps.w[i];
    proj.keep_out_of_walls(x, z, xn, zn, ps.u[i], ps.w[i]);
    moved2 = std::max(moved2, (xn - x) * (xn - x) + (zn - z) * (zn - z));  // after the stop at a wall
    ps.x[i] = state.domain.wrap_x(xn);
    ps.z[i] = state.domain.wrap_z(zn);
  }
  ctx.times.mark(Phase::Integration);
  return std::sqrt(moved2);
}

std::string MeshProjection::summary() const {
  if (!projection_)  // before initialise(): what the case asks for
    return fmt::format("projection on a background mesh of {} cells, {} solver",
                       params_.mesh_spacing > 0.0 ? fmt::format("{:.4g} m", params_.mesh_spacing) : "l0",
                       params_.linear_solver);
  const mesh::Grid& g = projection_->grid();
  return fmt::format("projection on a {} x {} mesh of {:.4g} m cells, {}, volume relaxation over {:.3g} s", g.nx,
                     g.nz, g.dx, solver_->describe(), params_.volume_relaxation_time);
}

std::string MeshProjection::summary_toml() const {
  if (!projection_) return "";
  const mesh::Grid& g = projection_->grid();
  return fmt::format(
      "mesh_cells = [{}, {}]\nmesh_spacing = {:.6g}\nlinear_solver = \"{}\"\nvolume_relaxation_time = {:.6g}", g.nx,
      g.nz, g.dx, solver_->name(), params_.volume_relaxation_time);
}

void MeshProjection::save(io::CheckpointWriter& w) const { w.reals("mesh_pressure", pressure_); }

void MeshProjection::load(const io::CheckpointReader& r) {
  std::vector<double> p = r.reals("mesh_pressure");
  if (p.size() != pressure_.size())
    throw std::runtime_error(fmt::format("{}: the checkpoint's mesh has {} cells, this case's {}", r.path().string(),
                                         p.size(), pressure_.size()));
  pressure_ = std::move(p);
}

std::size_t MeshProjection::bytes() const {
  return pressure_.capacity() * sizeof(double) + (projection_ ? projection_->bytes() : 0);
}

}  // namespace gs::isph
