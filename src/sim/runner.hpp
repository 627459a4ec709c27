#pragma once
// The time loop: advances a state with a pressure scheme to the end time and writes what a run
// produces (snapshots, diagnostics, probes, observers' series), flushing as it goes so that a
// crash or an interrupt loses nothing but the last interval. It writes checkpoints as it goes, from
// which a killed run continues bit-for-bit, and stops a run that becomes unstable.
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/log.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/stability.hpp"
#include "sim/step_driver.hpp"

namespace gs {

struct OutputPlan {
  std::filesystem::path dir;          // empty: write nothing (tests)
  double snapshot_interval = 0.0;     // s; 0: no snapshots
  double diagnostics_interval = 0.0;  // s; 0: every step
  // Wall-clock seconds between checkpoints (dir/checkpoint.h5), which are also written at the end and
  // on an interrupt; 0: none.
  double checkpoint_interval = 0.0;
  std::vector<std::array<double, 2>> probes;
  std::string case_text;  // the resolved case (every parameter), stored in every snapshot
};

// Something measured at every diagnostics time (e.g. the dam-break front).
struct Observer {
  std::string file;                  // CSV name in the run folder, e.g. "front.csv"
  std::vector<std::string> columns;  // after "time [s]"
  std::function<std::vector<double>(const SimState&)> measure;
  // Optional: called at the same times; a non-empty text is written to the run's log (an event, once).
  std::function<std::string(const SimState&)> note;
};

struct RunSummary {
  std::uint64_t steps = 0;
  double end_time = 0.0, wall_seconds = 0.0, particle_steps_per_second = 0.0;
  double max_density_variation = 0.0;       // largest |rho/rho0 - 1| of a fluid particle at the end of any step
  double max_wall_density_variation = 0.0;  // the same of a wall particle
  double min_dt = 0.0, max_dt = 0.0;
  std::size_t particles = 0, bytes_per_particle = 0;
  std::size_t neighbour_builds = 0;
  bool interrupted = false;
};

class Runner {
 public:
  Runner(SimState& state, PressureScheme& scheme, OutputPlan plan, io::Log& log);
  void add_observer(Observer o) { observers_.push_back(std::move(o)); }
  void set_stability_limits(StabilityLimits limits) { limits_ = limits; }
  // Continue from a checkpoint instead of the set-up's state: the state, scheme and observers are
  // those set-up built for the same case, which the checkpoint then overwrites, and the run folder's
  // files are continued. The summary counts the whole run, steps and wall time before it included.
  void resume_from(std::filesystem::path checkpoint) { resume_from_ = std::move(checkpoint); }
  RunSummary run(double end_time, bool progress_on_terminal);
  // Where the wall time of the steps went (of the whole run when resumed).
  [[nodiscard]] const PhaseTimes& times() const { return driver_.times(); }
  [[nodiscard]] StepDriver& driver() { return driver_; }

 private:
  SimState& state_;
  PressureScheme& scheme_;
  StepDriver driver_;
  OutputPlan plan_;
  io::Log& log_;
  std::vector<Observer> observers_;
  StabilityLimits limits_;
  std::filesystem::path resume_from_;
};

// Set by SIGINT/SIGTERM: the runner finishes the step, writes a snapshot and a checkpoint and stops.
void install_stop_handler();

}  // namespace gs
