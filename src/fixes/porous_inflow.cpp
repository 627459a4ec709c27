#include "fixes/porous_inflow.hpp"

#include <stdexcept>

#include "sim/state.hpp"

namespace gs {

PorousInflow::PorousInflow(const InflowSpec& spec) : spec_(spec) {
  if (!(spec.spacing > 0.0) || spec.layers < 1 || !(spec.velocity > 0.0))
    throw std::invalid_argument("porous inflow: the spacing, the layers and the velocity must be positive");
}

void PorousInflow::setup(SimState& state) {
  if (state.particles.count(Kind::Inflow) == 0)
    throw std::invalid_argument("porous inflow: the state has no inflow particles");
  set_velocity(state);
}

void PorousInflow::set_velocity(SimState& state) const {
  auto& ps = state.particles;
  const double u = spec_.velocity_at(state.time);
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::Inflow && !(ps.kind[i] == Kind::Fluid && ps.x[i] < spec_.x_in)) continue;
    ps.u[i] = u;
    ps.w[i] = 0.0;
  }
}

void PorousInflow::open_boundaries(const SimState& state, std::vector<OpenBoundary>& out) const {
  OpenBoundary b;
  b.kind = OpenBoundaryKind::PrescribedVelocity;
  b.line = spec_.x_in;
  b.surface = spec_.surface;
  b.velocity = spec_.velocity_at(state.time);
  out.push_back(b);
}

void PorousInflow::end_of_step(SimState& state) { set_velocity(state); }

void PorousInflow::before_neighbour_build(SimState& state) {
  auto& ps = state.particles;
  const std::size_t n = ps.size();
  const double back = spec_.layers * spec_.spacing;
  const double threshold = spec_.x_in - back;
  const double u = spec_.velocity_at(state.time);
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] == Kind::Fluid && ps.x[i] < threshold) {
      ps.kind[i] = Kind::Removed;
      mass_back_ += ps.m[i];
      ++count_back_;
      continue;
    }
    if (ps.kind[i] != Kind::Inflow || ps.x[i] < spec_.x_in) continue;
    ps.kind[i] = Kind::Fluid;
    mass_in_ += ps.m[i];
    ++count_in_;
    ps.add(Kind::Inflow, ps.x[i] - back, ps.z[i], ps.m[i], ps.rho[i], ps.phi[i]);
    ps.u.back() = u;
    ps.p.back() = ps.p[i];
  }
}

void PorousInflow::flux(BoundaryFlux& sum) const {
  sum.particles_in += count_in_;
  sum.mass_in += mass_in_;
  sum.particles_back += count_back_;
  sum.mass_back += mass_back_;
}

void PorousInflow::save(io::CheckpointWriter& w) const {
  w.real("mass_in", mass_in_);
  w.real("mass_back", mass_back_);
  w.count("count_in", count_in_);
  w.count("count_back", count_back_);
}

void PorousInflow::load(const io::CheckpointReader& r) {
  mass_in_ = r.real("mass_in");
  mass_back_ = r.real("mass_back");
  count_in_ = r.count("count_in");
  count_back_ = r.count("count_back");
}

}  // namespace gs
