#pragma once
// The checks that stop an unstable run after a step of either scheme, each naming the particle and the
// quantity, so that a diverging run stops within a few steps with its cause instead of crawling on or
// writing noise: a non-finite value, fluid far outside the set-up's box, a density variation beyond the
// limit, mechanical energy that a closed tank cannot gain, and a time step that collapsed.
#include <optional>
#include <string>

#include "sim/step_driver.hpp"

namespace gs {

struct StabilityLimits {
  // |rho/rho0 - 1| of a fluid particle beyond which the run stops; 0: not checked (the incompressible
  // scheme keeps rho0).
  double max_density_variation = 0.0;
  // In a closed tank (no open boundary, no periodic direction), the rise of the mechanical energy
  // (kinetic plus potential, diagnostics.csv) above its start value beyond which the run stops, as a
  // fraction of the fluid's energy above its lowest level at the start (its kinetic energy plus
  // sum m |g| (z - z_lowest)); 0: not checked. Viscosity only takes energy out of a closed tank.
  double max_energy_growth = 0.0;
  // A time step this far below the first one means particles collapsed onto each other: the run can
  // only crawl on.
  double min_time_step_fraction = 1e-3;
};

class StabilityGuard {
 public:
  // Fluid must stay in the box of the set-up's particles enlarged by 10 % of its size plus 10 h at the
  // sides and below, and by its largest extent plus 10 h above, where the jets of an open tank (a dam
  // break's run-up on a wall) rise well over the walls; not along a periodic direction, where the
  // wrap keeps particles in.
  StabilityGuard(const SimState& set_up, StabilityLimits limits);
  // Empty while the state is sound; otherwise what is wrong, e.g. "fluid particle 12 at (x, z) =
  // (0.1, 0.2) m has a non-finite velocity (u, w) = (nan, 0) m/s". A non-finite value of any particle
  // comes first, then fluid outside the box, a density variation beyond the limit, the energy of a
  // closed tank, and a collapsed time step (below min_time_step_fraction of the first).
  [[nodiscard]] std::optional<std::string> check(const SimState& state, const StepInfo& info);
  // The first time step, which a resumed run takes from its checkpoint (0 before the first step).
  [[nodiscard]] double first_dt() const { return first_dt_; }
  void set_first_dt(double dt) { first_dt_ = dt; }

 private:
  StabilityLimits limits_;
  double x_lo_ = 0.0, x_hi_ = 0.0, z_lo_ = 0.0, z_hi_ = 0.0;  // infinite along a periodic direction
  bool closed_ = false;                                       // no open boundary, no periodic direction
  double start_energy_ = 0.0, energy_scale_ = 0.0;            // J per unit width
  double first_dt_ = 0.0;
};

// Kinetic plus potential energy of the fluid, sum m (|u|^2 / 2 - g . r) (J per unit width), summed in
// particle order (the same number for any thread count).
double mechanical_energy(const SimState& state);

}  // namespace gs
