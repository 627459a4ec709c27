#include "sim/runner.hpp"

#include <fmt/format.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "io/checkpoint.hpp"
#include "io/progress.hpp"
#include "sim/run_outputs.hpp"
#include "sim/state_checkpoint.hpp"

namespace gs {

namespace {
std::atomic<bool> stop_requested{false};
// The first interrupt asks the run to stop cleanly after the step; a second one ends the program.
extern "C" void on_stop_signal(int sig) {
  stop_requested = true;
  std::signal(sig, SIG_DFL);
}
}  // namespace

void install_stop_handler() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

Runner::Runner(SimState& state, PressureScheme& scheme, OutputPlan plan, io::Log& log)
    : state_(state), scheme_(scheme), driver_(scheme), plan_(std::move(plan)), log_(log) {}

namespace {

using wall_clock = std::chrono::steady_clock;

// What the loop carries from step to step besides the state and the scheme, saved in checkpoints so
// that a resumed run records, writes and sums up as the uninterrupted run would have.
struct LoopState {
  double last_dt = 0.0, recorded_at = -1.0;
  double next_record = 0.0, next_snapshot = 0.0;
  bool snapshot_is_current = false;
  double first_dt = 0.0;
  double min_dt = std::numeric_limits<double>::max(), max_dt = 0.0, max_density_variation = 0.0,
         max_wall_density_variation = 0.0;
  double particle_steps = 0.0, wall_seconds = 0.0;  // of the whole run, up to the last checkpoint
  OutputCounts outputs;

  // The real-valued fields by name.
  template <class Self>
  static auto reals(Self& s) {
    return std::array{std::pair{"last_dt", &s.last_dt},
                      std::pair{"recorded_at", &s.recorded_at},
                      std::pair{"next_record", &s.next_record},
                      std::pair{"next_snapshot", &s.next_snapshot},
                      std::pair{"first_dt", &s.first_dt},
                      std::pair{"min_dt", &s.min_dt},
                      std::pair{"max_dt", &s.max_dt},
                      std::pair{"max_density_variation", &s.max_density_variation},
                      std::pair{"max_wall_density_variation", &s.max_wall_density_variation},
                      std::pair{"particle_steps", &s.particle_steps},
                      std::pair{"wall_seconds", &s.wall_seconds}};
  }

  void save(io::CheckpointWriter& w, const PhaseTimes& times) const {
    for (const auto& [name, value] : reals(*this)) w.real(name, *value);
    w.count("snapshot_is_current", snapshot_is_current ? 1 : 0);
    w.count("rows", outputs.rows);
    w.count("snapshots", outputs.snapshots);
    std::vector<double> phases(phase_names.size());
    for (std::size_t p = 0; p < phases.size(); ++p) phases[p] = times.seconds(static_cast<Phase>(p));
    w.reals("phase_seconds", phases);
  }

  void load(const io::CheckpointReader& r, PhaseTimes& times) {
    for (const auto& [name, value] : reals(*this)) *value = r.real(name);
    snapshot_is_current = r.count("snapshot_is_current") != 0;
    outputs = {r.count("rows"), r.count("snapshots")};
    const std::vector<double> phases = r.reals("phase_seconds");
    if (phases.size() != phase_names.size())
      throw std::runtime_error(r.path().string() + ": the checkpoint's phase times are not this program's");
    times.reset();
    for (std::size_t p = 0; p < phases.size(); ++p) times.add(static_cast<Phase>(p), phases[p]);
  }
};

}  // namespace

RunSummary Runner::run(double end_time, bool progress_on_terminal) {
  driver_.initialise(state_);
  log_.line(scheme_.summary());
  // The domain that fluid must stay in is the set-up's, also when a checkpoint then replaces the state.
  StabilityGuard guard(state_, limits_);
  LoopState loop;
  if (!resume_from_.empty()) {
    const io::CheckpointReader r(resume_from_);
    load_state(r.section("state"), state_);
    driver_.load(r.section("scheme"));
    loop.load(r.section("runner"), driver_.times());
    guard.set_first_dt(loop.first_dt);
    log_.line(fmt::format("resumed from t = {:.9g} s (step {})", state_.time, state_.step));
  }
  RunOutputs out(plan_, observers_, resume_from_.empty() ? std::nullopt : std::optional<OutputCounts>(loop.outputs));
  auto record = [&] {
    loop.recorded_at = state_.time;
    out.record(state_, loop.last_dt);
    for (const auto& o : observers_)
      if (o.note)
        if (const std::string text = o.note(state_); !text.empty()) log_.line(text);
    if (const std::string text = state_.fixes.notes(state_); !text.empty()) log_.line(text);
  };
  auto snapshot = [&] { out.snapshot(state_, driver_); };
  if (resume_from_.empty()) {
    record();
    snapshot();
    loop.next_record = state_.time + plan_.diagnostics_interval;
    loop.next_snapshot = state_.time + plan_.snapshot_interval;
    loop.snapshot_is_current = true;
  }

  io::Progress progress(end_time, progress_on_terminal);
  const auto t0 = wall_clock::now();
  const double particle_steps_before = loop.particle_steps;
  const bool checkpoints = !plan_.dir.empty() && plan_.checkpoint_interval > 0.0;
  const auto checkpoint_every = std::chrono::duration_cast<wall_clock::duration>(
      std::chrono::duration<double>(checkpoints ? plan_.checkpoint_interval : 0.0));
  auto next_checkpoint = t0 + checkpoint_every;
  const double wall_before = loop.wall_seconds;
  // The step and time of the last checkpoint in the run folder, the one resumed from to begin with.
  std::optional<std::pair<std::uint64_t, double>> checkpointed;
  if (!resume_from_.empty()) checkpointed.emplace(state_.step, state_.time);
  auto checkpoint = [&] {
    if (!checkpoints) return;
    loop.outputs = out.counts();
    loop.wall_seconds = wall_before + std::chrono::duration<double>(wall_clock::now() - t0).count();
    io::write_checkpoint(plan_.dir / "checkpoint.h5", [&](io::CheckpointWriter& w) {
      io::CheckpointWriter state = w.section("state"), scheme = w.section("scheme"), runner = w.section("runner");
      save_state(state, state_);
      driver_.save(scheme);
      loop.save(runner, driver_.times());
    });
    checkpointed.emplace(state_.step, state_.time);
  };
  // Stops the run as diverged. The bad state goes to the last snapshot but not to a checkpoint, which
  // keeps the last good state.
  auto diverged = [&](const std::string& why) {
    snapshot();
    progress.finish();
    std::string kept;
    if (checkpointed)
      kept = fmt::format("; checkpoint.h5 keeps the last good state (step {}, t = {:.6g} s)", checkpointed->first,
                         checkpointed->second);
    return std::runtime_error(fmt::format(
        "the solution diverged at step {}, t = {:.6g} s: {}; the bad state was written as the last snapshot for "
        "diagnosis{}",
        state_.step, state_.time, why, kept));
  };
  bool interrupted = false;
  const double eps = 1e-12 * std::max(1.0, end_time);
  while (state_.time < end_time - eps) {
    if (stop_requested) {
      interrupted = true;
      break;
    }
    const StepInfo info = driver_.step(state_);
    loop.last_dt = info.dt;
    loop.min_dt = std::min(loop.min_dt, info.dt);
    loop.max_dt = std::max(loop.max_dt, info.dt);
    loop.max_density_variation = std::max(loop.max_density_variation, info.max_density_variation);
    loop.max_wall_density_variation = std::max(loop.max_wall_density_variation, info.max_wall_density_variation);
    loop.particle_steps += static_cast<double>(state_.particles.size());
    loop.snapshot_is_current = false;
    if (const auto problem = guard.check(state_, info)) throw diverged(*problem);
    if (!info.finite) throw diverged("a particle's state is not finite");
    loop.first_dt = guard.first_dt();
    if (state_.time >= loop.next_record - eps) {
      record();
      loop.next_record += plan_.diagnostics_interval;
      if (plan_.diagnostics_interval > 0.0 && loop.next_record <= state_.time)
        loop.next_record = state_.time + plan_.diagnostics_interval;
    }
    if (plan_.snapshot_interval > 0.0 && state_.time >= loop.next_snapshot - eps) {
      snapshot();
      loop.snapshot_is_current = true;
      loop.next_snapshot += plan_.snapshot_interval;
    }
    progress.update(state_.time, state_.step, loop.particle_steps - particle_steps_before);
    if (checkpoints && wall_clock::now() >= next_checkpoint) {
      checkpoint();
      next_checkpoint = wall_clock::now() + checkpoint_every;
    }
  }
  progress.finish();
  if (loop.recorded_at != state_.time) record();
  if (!loop.snapshot_is_current) {
    snapshot();
    loop.snapshot_is_current = true;
  }
  checkpoint();

  RunSummary sum;
  sum.interrupted = interrupted;
  sum.wall_seconds = wall_before + std::chrono::duration<double>(wall_clock::now() - t0).count();
  sum.steps = state_.step;
  sum.end_time = state_.time;
  sum.particles = state_.particles.size();
  sum.particle_steps_per_second = sum.wall_seconds > 0 ? loop.particle_steps / sum.wall_seconds : 0.0;
  sum.neighbour_builds = state_.neighbours.builds();
  sum.min_dt = loop.min_dt > loop.max_dt ? 0.0 : loop.min_dt;
  sum.max_dt = loop.max_dt;
  sum.max_density_variation = loop.max_density_variation;
  sum.max_wall_density_variation = loop.max_wall_density_variation;
  sum.bytes_per_particle = driver_.bytes_per_particle(state_);
  return sum;
}

}  // namespace gs
