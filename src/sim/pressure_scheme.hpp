#pragma once
// The interface both pressure schemes (wcsph/, isph/) implement. A scheme owns its working arrays
// and advances the shared state by one time step; everything else (particles, neighbours,
// closures, boundaries, output) is the shared layer's.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/snapshot_writer.hpp"
#include "sim/phase_times.hpp"
#include "sim/state.hpp"

namespace gs {

struct StepInfo {
  double dt = 0.0;
  double max_speed = 0.0;              // |u| max over fluid particles at the end of the step
  double max_accel = 0.0;              // |du/dt| max over fluid particles at the start of the step
  double max_density_variation = 0.0;  // max |rho/rho0 - 1| over fluid particles at the end of the step
  bool finite = true;                  // every particle's state is a finite number
};

class PressureScheme {
 public:
  virtual ~PressureScheme() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Called once before the first step: particles carry hydrostatic pressure from the case set-up.
  virtual void initialise(SimState& state) = 0;
  virtual StepInfo advance(SimState& state) = 0;
  // One line for the log: the scheme's key numbers (for WCSPH the speed of sound).
  [[nodiscard]] virtual std::string summary() const = 0;
  // The same numbers as TOML lines for the run's summary.toml (e.g. "sound_speed = 14.98").
  [[nodiscard]] virtual std::string summary_toml() const = 0;
  [[nodiscard]] virtual std::size_t bytes() const = 0;
  // Per-particle fields the scheme adds to each snapshot (e.g. the modelled turbulent shear stress),
  // valid until the next advance().
  virtual void snapshot_fields(const SimState& state, std::vector<io::ScalarField>& fields) {
    (void)state;
    (void)fields;
  }
  // What a checkpoint needs of the scheme beyond the state for the run to continue bit-for-bit: the
  // working arrays that carry over from one step to the next. load() follows initialise() on a state
  // that set-up built afresh.
  virtual void save(io::CheckpointWriter& w) const { (void)w; }
  virtual void load(const io::CheckpointReader& r) { (void)r; }
  // Where the wall time of advance() went, summed over all steps so far.
  [[nodiscard]] const PhaseTimes& times() const { return times_; }
  PhaseTimes& times() { return times_; }

 protected:
  PhaseTimes times_;
};

}  // namespace gs
