#include "case/run_cost.hpp"

#include <algorithm>
#include <cmath>

namespace gs {

RunCost estimate_run_cost(const SimState& state, const PressureScheme& scheme, double reference_speed,
                          double end_time) {
  const auto& ps = state.particles;
  double speed = reference_speed;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (fluid_like(ps.kind[i])) speed = std::max(speed, std::hypot(ps.u[i], ps.w[i]));
  const TimeStepRule& rule = state.time_step;
  const double h = state.discretisation.h, nu = state.fluid.nu, g = state.fluid.g_magnitude();
  const double signal = scheme.signal_speed(speed);
  RunCost cost;
  cost.particles = ps.size();
  cost.first_dt = rule.dt_max;
  cost.limit = "numerics.max_time_step";
  auto consider = [&](double dt, const char* term) {
    if (dt < cost.first_dt) {
      cost.first_dt = dt;
      cost.limit = term;
    }
  };
  if (signal > 0.0) consider(rule.cfl * h / signal, "the CFL limit cfl h / signal speed");
  if (nu > 0.0) consider(rule.viscous * h * h / nu, "the viscous limit viscous_number h^2 / nu");
  if (g > 0.0) consider(rule.force * std::sqrt(h / g), "the body-force limit force_number sqrt(h / |g|)");
  cost.steps = end_time / cost.first_dt;
  return cost;
}

}  // namespace gs
