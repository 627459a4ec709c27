#pragma once
// The interface a pressure scheme (wcsph/, isph/) implements. A step is one or more stages, each a force
// evaluation followed by an integration; the step driver (step_driver.hpp) owns everything around them:
// the neighbour list, porosity and drag, the fixes' life cycle, the time step, the clock. A scheme owns
// its working arrays and imposes the open boundaries of the step its own way.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/snapshot_writer.hpp"
#include "sim/state.hpp"
#include "sim/step_context.hpp"

namespace gs {

class PressureScheme {
 public:
  virtual ~PressureScheme() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Once before the first step: particles carry hydrostatic pressure from the case set-up.
  virtual void initialise(SimState& state, StepContext& ctx) = 0;
  // Force evaluations per step (a predictor-corrector: 2; a projection: 1).
  [[nodiscard]] virtual int stages() const = 0;
  // The neighbour build reordered the particles (NeighbourList::last_order): particle i is the old
  // order[i], or new where order[i] is out of range.
  virtual void reordered(const std::vector<std::uint32_t>& order) { (void)order; }
  // Before the first stage, with the neighbours, porosity and drag of the step current.
  virtual void begin_step(SimState& state, StepContext& ctx) {
    (void)state;
    (void)ctx;
  }
  // The scheme's forces of a stage into ctx.ax, ctx.az (gravity included), with the open boundaries
  // it imposes as forces; the driver then adds the fixes'.
  virtual void forces(SimState& state, StepContext& ctx, int stage) = 0;
  // The speed of the time step's CFL limit for the largest fluid speed (c0 + |u| for WCSPH).
  [[nodiscard]] virtual double signal_speed(double max_flow_speed) const = 0;
  // Integrates a stage over dt; after the last stage the particles are at t + dt (the driver advances the
  // clock). Returns how far a particle may have moved in the stage (for the neighbour list's skin).
  virtual double integrate(SimState& state, StepContext& ctx, int stage, double dt) = 0;

  // One line for the log: the scheme's key numbers (for WCSPH the speed of sound).
  [[nodiscard]] virtual std::string summary() const = 0;
  // The same numbers as TOML lines for the run's summary.toml (e.g. "sound_speed = 14.98").
  [[nodiscard]] virtual std::string summary_toml() const = 0;
  [[nodiscard]] virtual std::size_t bytes() const = 0;
  // Per-particle fields the scheme adds to each snapshot, valid until the next step.
  virtual void snapshot_fields(const SimState& state, std::vector<io::ScalarField>& fields) {
    (void)state;
    (void)fields;
  }
  // What a checkpoint needs of the scheme beyond the state and the driver for the run to continue
  // bit-for-bit: the working arrays that carry over from one step to the next. load() follows
  // initialise() on a state that set-up built afresh.
  virtual void save(io::CheckpointWriter& w) const { (void)w; }
  virtual void load(const io::CheckpointReader& r) { (void)r; }
};

}  // namespace gs
