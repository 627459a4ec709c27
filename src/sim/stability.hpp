#pragma once
// The checks that stop an unstable run after a step, each naming the particle and the quantity, so
// that a diverging run stops with its cause instead of crawling on or writing noise (the runner also
// stops a run whose time step collapsed).
#include <optional>
#include <string>

#include "sim/step_driver.hpp"

namespace gs {

struct StabilityLimits {
  // |rho/rho0 - 1| of a fluid particle beyond which the run stops; 0: not checked (the incompressible
  // scheme keeps rho0).
  double max_density_variation = 0.0;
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
  // comes first, then fluid outside the box, then a density variation beyond the limit.
  [[nodiscard]] std::optional<std::string> check(const SimState& state, const StepInfo& info) const;

 private:
  StabilityLimits limits_;
  double x_lo_ = 0.0, x_hi_ = 0.0, z_lo_ = 0.0, z_hi_ = 0.0;  // infinite along a periodic direction
};

}  // namespace gs
