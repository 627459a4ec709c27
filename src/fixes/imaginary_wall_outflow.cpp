#include "fixes/imaginary_wall_outflow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "observers/water_level.hpp"
#include "sim/state.hpp"

namespace gs {

ImaginaryWallOutflow::ImaginaryWallOutflow(const OutflowSpec& spec) : spec_(spec), height_(spec.wall_height) {
  if (!(spec.spacing > 0.0) || spec.layers < 1 || !(spec.wall_height > 0.0))
    throw std::invalid_argument("imaginary wall: the spacing, the layers and the wall height must be positive");
  surface_.fill(std::numeric_limits<double>::quiet_NaN());
  if (spec_.control) next_adjustment_ = spec_.control->interval;
}

void ImaginaryWallOutflow::before_neighbour_build(SimState& state) {
  auto& ps = state.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::Fluid || ps.x[i] <= spec_.x_out) continue;
    ps.kind[i] = Kind::Removed;
    mass_out_ += ps.m[i];
    ++count_out_;
  }
}

void ImaginaryWallOutflow::open_boundaries(const SimState& state, std::vector<OpenBoundary>& out) const {
  (void)state;
  OpenBoundary b;
  b.kind = OpenBoundaryKind::HydrostaticPressure;
  b.line = spec_.x_out;
  b.surface = spec_.z_b + height_;
  b.lattice = lattice();
  b.relaxing_factor = spec_.relaxing_factor;
  out.push_back(b);
}

void ImaginaryWallOutflow::end_of_step(SimState& state) {
  if (!spec_.control || frozen_ || state.time < next_adjustment_) return;
  next_adjustment_ += spec_.control->interval;
  adjust(state);
}

void ImaginaryWallOutflow::adjust(SimState& state) {
  const OutflowControl& c = *spec_.control;
  const double previous_depth = surface_[1];
  const double x[3] = {c.x_l, c.x_m, c.x_r};
  for (int k = 0; k < 3; ++k) surface_[k] = water_level(state, x[k], c.z_floor);
  const double drop = surface_[0] - surface_[2];
  height_ = std::max(spec_.spacing, height_ + c.gain * drop);
  const bool steady = std::abs(drop) < c.tolerance && std::isfinite(previous_depth) &&
                      std::abs(surface_[1] - previous_depth) < c.tolerance;
  steady_ = steady ? steady_ + 1 : 0;
  if (steady_ >= c.settle || state.time >= c.spin_up) {
    frozen_ = true;
    frozen_at_ = state.time;
  }
}

void ImaginaryWallOutflow::flux(BoundaryFlux& sum) const {
  sum.particles_out += count_out_;
  sum.mass_out += mass_out_;
}

std::string ImaginaryWallOutflow::note(const SimState& state) {
  (void)state;
  if (!spec_.control || !frozen_ || freeze_noted_) return {};
  freeze_noted_ = true;
  const OutflowControl& c = *spec_.control;
  return fmt::format(
      "{}{:.4f} m at t = {:.6g} s ({}); the surface fell {:.1f} mm from X_l to X_r at the last adjustment",
      wall_freeze_note, height_, frozen_at_,
      froze_level()
          ? fmt::format("surface level and depth steady within {:.1f} mm for {} adjustments", 1e3 * c.tolerance,
                        c.settle)
          : fmt::format("end of the spin-up, before the surface was level and the depth steady within {:.1f} mm",
                        1e3 * c.tolerance),
      1e3 * (surface_[0] - surface_[2]));
}

void ImaginaryWallOutflow::save(io::CheckpointWriter& w) const {
  w.real("wall_height", height_);
  w.real("mass_out", mass_out_);
  w.count("count_out", count_out_);
  w.count("frozen", frozen_ ? 1 : 0);
  w.real("frozen_at", frozen_at_);
  w.real("next_adjustment", next_adjustment_);
  w.count("steady", static_cast<std::uint64_t>(steady_));
  w.reals("surface", surface_);
}

void ImaginaryWallOutflow::load(const io::CheckpointReader& r) {
  height_ = r.real("wall_height");
  mass_out_ = r.real("mass_out");
  count_out_ = r.count("count_out");
  frozen_ = r.count("frozen") != 0;
  frozen_at_ = r.real("frozen_at");
  next_adjustment_ = r.real("next_adjustment");
  steady_ = static_cast<int>(r.count("steady"));
  const std::vector<double> surface = r.reals("surface");
  if (surface.size() != surface_.size())
    throw std::runtime_error(r.path().string() + ": the imaginary wall's surface levels are not three values");
  std::copy(surface.begin(), surface.end(), surface_.begin());
}

}  // namespace gs
