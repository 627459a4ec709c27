#pragma once
// What the step driver (step_driver.hpp) keeps for every scheme and hands it during a step: the
// accelerations the scheme's forces and the fixes' forces add into, the drag rates and the turbulent
// stress of the shared closures, the open boundaries to impose, and the clock of the step's phases.
#include <cstddef>
#include <vector>

#include "boundaries/open_boundary.hpp"
#include "closures/turbulent_stress_field.hpp"
#include "sim/phase_times.hpp"

namespace gs {

struct StepContext {
  // Per particle: the acceleration of the present force evaluation (m/s^2), and the drag rate
  // K = K_v + K_d |u^n| of Eq. (6) (1/s; 0 outside a porous medium and for non-fluid particles).
  std::vector<double> ax, az, drag;
  // With a turbulence closure: the stress a sweep reads and the gradient it sums (Section 3.3).
  TurbulentStressField stress;
  // The fixes' open boundaries at the start of the step (fixes/fix.hpp).
  std::vector<OpenBoundary> open_boundaries;
  PhaseTimes times;

  // Sizes the per-particle arrays for n particles (with room to grow, so that an inflow adding
  // particles does not allocate at every build).
  void resize(std::size_t n) {
    for (auto* v : {&ax, &az, &drag}) {
      if (n > v->capacity()) v->reserve(n + n / 16);
      v->resize(n);
    }
  }
  [[nodiscard]] std::size_t bytes() const {
    return (ax.capacity() + az.capacity() + drag.capacity()) * sizeof(double) + stress.bytes();
  }
};

}  // namespace gs
