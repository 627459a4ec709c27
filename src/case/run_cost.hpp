#pragma once
// What a run of a case will take, before it runs: its particles, the first time step of the time-step
// rule (with the case's reference speed and body force) and the steps to the end time. Set-up refuses a
// case whose steps exceed numerics.max_steps, so that `check` and `run` refuse alike a run that could
// never finish (a gravity of 1e30, a viscosity of 1e30, a maximum time step of 1e-300).
#include <cstddef>
#include <string>

#include "sim/pressure_scheme.hpp"
#include "sim/state.hpp"

namespace gs {

struct RunCost {
  std::size_t particles = 0;
  double first_dt = 0.0;  // s
  double steps = 0.0;     // to the end time at the first time step
  std::string limit;      // the term of the time-step rule that sets first_dt, e.g. "cfl h / (c0 + |u|)"
};

// reference_speed: the layout's (sqrt(2 g H) of a tank, the inflow velocity); the fluid's own speeds at
// the start count too.
RunCost estimate_run_cost(const SimState& state, const PressureScheme& scheme, double reference_speed,
                          double end_time);

}  // namespace gs
