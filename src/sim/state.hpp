#pragma once
// Everything a pressure scheme advances: particles, domain, neighbours, fluid and discretisation.
#include <cmath>
#include <cstdint>
#include <optional>

#include "fixes/fix.hpp"
#include "closures/porous_medium.hpp"
#include "closures/turbulence.hpp"
#include "kernel/kernel.hpp"
#include "neighbours/domain.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particle_set.hpp"

namespace gs {

struct FluidProperties {
  double rho0 = 1000.0;         // reference (intrinsic) density, kg/m^3
  double nu = 1.0e-6;           // kinematic viscosity nu_0, m^2/s
  double gx = 0.0, gz = -9.81;  // body force per unit mass (gravity tilted by the bed slope, plus any extra)
  [[nodiscard]] double mu() const { return rho0 * nu; }
  [[nodiscard]] double g_magnitude() const { return std::hypot(gx, gz); }
};

struct Discretisation {
  double l0 = 0.0;  // clear-water particle spacing, m
  double h = 0.0;   // smoothing length, m
  KernelType kernel = KernelType::CubicSpline;
  [[nodiscard]] double support() const { return 2.0 * h; }
};

// Coefficients of the time-step rule (shared by both schemes):
//   dt = min( cfl * h / signal_speed, viscous * h^2 / nu, force * sqrt(h / |a|max) ),
// where the signal speed is c0 + |u|max for WCSPH and |u|max for ISPH.
struct TimeStepRule {
  double cfl = 0.125, viscous = 0.125, force = 0.25;
  double dt_max = 1.0;
  [[nodiscard]] double dt(double h, double signal_speed, double nu, double max_accel) const {
    double d = dt_max;
    if (signal_speed > 0.0) d = std::min(d, cfl * h / signal_speed);
    if (nu > 0.0) d = std::min(d, viscous * h * h / nu);
    if (max_accel > 0.0) d = std::min(d, force * std::sqrt(h / max_accel));
    return d;
  }
};

struct SimState {
  SimState(ParticleSet p, Domain d, FluidProperties f, Discretisation disc, double skin)
      : particles(std::move(p)), domain(d), fluid(f), discretisation(disc), neighbours(disc.support(), skin) {
    particles.shrink_to_fit();
  }
  ParticleSet particles;
  Domain domain;
  FluidProperties fluid;
  Discretisation discretisation;
  NeighbourList neighbours;
  TimeStepRule time_step;
  // The porous medium the fluid particles move through, if any: it sets their porosity from their
  // elevation every step and drags them (Eq. 6).
  std::optional<PorousMedium> porous;
  // The sub-particle-scale turbulence closure, if any (Section 3.3).
  std::optional<TurbulenceClosure> turbulence;
  // Open boundaries and other fixes (fixes/fix.hpp).
  Fixes fixes;
  double time = 0.0;
  std::uint64_t step = 0;
};

// Rebuilds the neighbour list when the particles may have moved too far, after the fixes have added
// or removed particles (the only moment they may). Returns whether it rebuilt: the particles were then
// reordered (NeighbourList::last_order).
inline bool rebuild_neighbours_if_needed(SimState& state) {
  if (!state.neighbours.needs_rebuild()) return false;
  state.fixes.before_neighbour_build(state);
  state.neighbours.build(state.particles, state.domain);
  return true;
}

}  // namespace gs
