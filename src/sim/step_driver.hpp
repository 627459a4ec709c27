#pragma once
// One time step of any pressure scheme: the skeleton every scheme shares and the whole life cycle of
// the fixes. From t^n:
//   1. when the particles may have moved more than half the neighbour skin: the fixes add or remove
//      particles (before_neighbour_build), the list is rebuilt, and everything per particle that carries
//      over (the turbulent stress, the scheme's arrays) follows the new order;
//   2. porosity and drag of every fluid particle from where it is (closures/porosity_update.hpp), and
//      the fixes' open boundaries at t^n;
//   3. for each of the scheme's stages: its forces, then the fixes' (after_force); after the first, the
//      time step dt = TimeStepRule(signal speed, |a|max) over the fluid; then the stage's integration;
//   4. the clock and the neighbour list's displacement advance, the step's extremes are measured, and
//      the fixes end the step (end_of_step).
#include <cstdint>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/snapshot_writer.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/state.hpp"
#include "sim/step_context.hpp"

namespace gs {

struct StepInfo {
  double dt = 0.0;
  double max_speed = 0.0;                   // |u| max over fluid particles at the end of the step
  double max_accel = 0.0;                   // |du/dt| max over fluid particles at the start of the step
  double max_density_variation = 0.0;       // max |rho/rho0 - 1| over fluid particles at the end of the step
  double max_wall_density_variation = 0.0;  // the same over wall particles
  bool finite = true;                       // every particle's state is a finite number
};

class StepDriver {
 public:
  explicit StepDriver(PressureScheme& scheme) : scheme_(scheme) {}
  // A driver of `scheme`, a copy of other's scheme, that carries on from where other stands (a
  // benchmark repeats the same steps from one warmed-up state).
  StepDriver(PressureScheme& scheme, const StepDriver& other) : scheme_(scheme), ctx_(other.ctx_) {}
  // Once before the first step: the fixes' set-up, then the scheme's.
  void initialise(SimState& state);
  StepInfo step(SimState& state);

  [[nodiscard]] PressureScheme& scheme() const { return scheme_; }
  // Where the wall time of the steps went, summed over all steps so far.
  [[nodiscard]] const PhaseTimes& times() const { return ctx_.times; }
  PhaseTimes& times() { return ctx_.times; }
  // The turbulent stress (with a closure) and the scheme's own fields.
  void snapshot_fields(const SimState& state, std::vector<io::ScalarField>& fields);
  [[nodiscard]] std::size_t bytes() const { return ctx_.bytes() + scheme_.bytes(); }
  // The memory of a run per particle: the particle arrays, the neighbour list, the driver's and the
  // scheme's arrays.
  [[nodiscard]] std::size_t bytes_per_particle(const SimState& state) const;
  // The turbulent stress of the last sweep and what the scheme carries over, in one section.
  void save(io::CheckpointWriter& w) const;
  void load(const io::CheckpointReader& r);

 private:
  PressureScheme& scheme_;
  StepContext ctx_;
};

}  // namespace gs
