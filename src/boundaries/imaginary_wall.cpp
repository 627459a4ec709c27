#include "boundaries/imaginary_wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/water_level.hpp"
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

void ImaginaryWallOutflow::after_force(const SimState& state, double* ax, double* az) {
  if (!spec_.pressure_force) return;
  const auto& ps = state.particles;
  const double h = state.discretisation.h, l0 = spec_.spacing, dv = l0 * l0;
  const double rho_g = state.fluid.rho0 * std::abs(state.fluid.gz);
  const std::vector<double>& scale = state.neighbours.smoothing_scale();
  const std::size_t n = ps.size();
  with_kernel(state.discretisation.kernel, h, [&](const auto& kernel) {
    using Kernel = std::decay_t<decltype(kernel)>;
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
      if (ps.kind[a] != Kind::Fluid) continue;
      const double sa = scale.empty() ? 1.0 : scale[a];
      const double gap = spec_.x_out - ps.x[a];
      if (gap <= 0.0 || gap >= 2.0 * h * sa) continue;
      const double F_o = spec_.relaxing_factor ? gap / (2.0 * h * sa) : 1.0;
      // The pair's smoothing length is the mean of the two, as in the pair loop (porosity 1: scale 1).
      const double sab = 0.5 * (sa + 1.0);
      const Kernel k(h * sab, kernel.inv_h / sab);
      double sx = 0.0, sz = 0.0;
      for_each_imaginary(ps.x[a], ps.z[a], k.support(), [&](double dx, double dz, double z_o) {
        const double f = k.F(std::sqrt(dx * dx + dz * dz)) * (ps.p[a] + pressure(rho_g, z_o));
        sx += f * dx;
        sz += f * dz;
      });
      const double c = -F_o * dv / ps.rho[a];  // Eq. (8)
      ax[a] += c * sx;
      az[a] += c * sz;
    }
  });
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
