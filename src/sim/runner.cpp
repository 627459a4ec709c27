#include "sim/runner.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>
#include <optional>
#include <stdexcept>

#include "analysis/diagnostics.hpp"
#include "io/csv_writer.hpp"
#include "io/progress.hpp"
#include "io/snapshot_writer.hpp"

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

// The files of one run; none when the plan has no folder.
struct Runner::Outputs {
  std::optional<io::SnapshotWriter> snapshots;
  std::optional<io::CsvWriter> diagnostics, probes;
  std::vector<io::CsvWriter> observed;
  std::vector<std::int32_t> kind;  // reused buffer for the kind field
};

Runner::Runner(SimState& state, PressureScheme& scheme, OutputPlan plan, io::Log& log)
    : state_(state), scheme_(scheme), plan_(std::move(plan)), log_(log) {}

namespace {

void write_snapshot(io::SnapshotWriter& w, const SimState& s, PressureScheme& scheme, std::vector<std::int32_t>& kind) {
  const auto& ps = s.particles;
  kind.assign(ps.kind.size(), 0);
  for (std::size_t i = 0; i < ps.size(); ++i) kind[i] = static_cast<std::int32_t>(ps.kind[i]);
  io::Snapshot snap;
  snap.time = s.time;
  snap.step = s.step;
  snap.x = ps.x;
  snap.z = ps.z;
  snap.scalars = {
      {"density", "kg/m^3", ps.rho}, {"pressure", "Pa", ps.p}, {"mass", "kg/m", ps.m}, {"porosity", "-", ps.phi}};
  scheme.snapshot_fields(s, snap.scalars);
  snap.vectors = {{"velocity", "m/s", ps.u, ps.w}};
  snap.ints = {{"kind", kind}};
  w.write(snap);
}

}  // namespace

RunSummary Runner::run(double end_time, bool progress_on_terminal) {
  Outputs out;
  if (!plan_.dir.empty()) {
    out.snapshots.emplace(plan_.dir, plan_.case_text);
    out.snapshots->set_kind_legend(kind_legend);
    out.diagnostics.emplace(plan_.dir / "diagnostics.csv",
                            std::vector<std::string>{"time [s]", "dt [s]", "step", "kinetic_energy [J/m]",
                                                     "potential_energy [J/m]", "fluid_mass [kg/m]", "fluid_particles",
                                                     "max_density_variation [-]", "mean_neighbours"});
    if (!plan_.probes.empty()) {
      std::vector<std::string> cols{"time [s]"};
      for (const auto& p : plan_.probes) cols.push_back(fmt::format("p(x={:g} z={:g}) [Pa]", p[0], p[1]));
      out.probes.emplace(plan_.dir / "probes.csv", cols,
                         "pressure at the probe points, kernel average of fluid particles");
    }
    for (const auto& o : observers_) {
      std::vector<std::string> cols{"time [s]"};
      cols.insert(cols.end(), o.columns.begin(), o.columns.end());
      out.observed.emplace_back(plan_.dir / o.file, cols);
    }
  }

  RunSummary sum;
  double last_dt = 0.0, recorded_at = -1.0;
  auto record = [&] {
    recorded_at = state_.time;
    if (!state_.neighbours.built()) state_.neighbours.build(state_.particles, state_.domain);
    const Diagnostics d = measure(state_);
    if (out.diagnostics)
      out.diagnostics->row({state_.time, last_dt, static_cast<double>(state_.step), d.kinetic, d.potential,
                            d.fluid_mass, static_cast<double>(d.fluid_count), d.max_density_variation,
                            d.mean_neighbours});
    if (out.probes) {
      std::vector<double> row{state_.time};
      for (const auto& p : plan_.probes) row.push_back(probe_pressure(state_, p[0], p[1]));
      out.probes->row(row);
    }
    for (std::size_t k = 0; k < observers_.size(); ++k) {
      std::vector<double> row{state_.time};
      const auto v = observers_[k].measure(state_);
      row.insert(row.end(), v.begin(), v.end());
      if (k < out.observed.size()) out.observed[k].row(row);
    }
  };
  auto snapshot = [&] {
    if (out.snapshots) write_snapshot(*out.snapshots, state_, scheme_, out.kind);
  };

  state_.fixes.setup(state_);
  scheme_.initialise(state_);
  log_.line(scheme_.summary());
  record();
  snapshot();
  double next_record = state_.time + plan_.diagnostics_interval;
  double next_snapshot = state_.time + plan_.snapshot_interval;
  bool snapshot_is_current = true;

  io::Progress progress(end_time, progress_on_terminal);
  const auto t0 = std::chrono::steady_clock::now();
  double particle_steps = 0.0;
  sum.min_dt = std::numeric_limits<double>::max();
  // A time step this far below the first one means particles collapsed onto each other: the run can
  // only crawl on, so it stops as if it had diverged.
  constexpr double collapse_fraction = 1e-3;
  double first_dt = 0.0;
  const double eps = 1e-12 * std::max(1.0, end_time);
  while (state_.time < end_time - eps) {
    if (stop_requested) {
      sum.interrupted = true;
      break;
    }
    const StepInfo info = scheme_.advance(state_);
    state_.fixes.end_of_step(state_);
    last_dt = info.dt;
    sum.min_dt = std::min(sum.min_dt, info.dt);
    sum.max_dt = std::max(sum.max_dt, info.dt);
    sum.max_density_variation = std::max(sum.max_density_variation, info.max_density_variation);
    particle_steps += static_cast<double>(state_.particles.size());
    snapshot_is_current = false;
    if (!info.finite) {
      snapshot();
      progress.finish();
      throw std::runtime_error(fmt::format(
          "the solution diverged at t = {:.6g} s (step {}): a particle's state is not finite; the state was written "
          "as the last snapshot",
          state_.time, state_.step));
    }
    if (first_dt == 0.0) first_dt = info.dt;
    if (info.dt < collapse_fraction * first_dt) {
      snapshot();
      progress.finish();
      throw std::runtime_error(fmt::format(
          "the solution diverged at t = {:.6g} s (step {}): the time step fell to {:.3g} s, below {:g} of the first "
          "step's {:.3g} s (largest density variation {:.3g} %); the state was written as the last snapshot",
          state_.time, state_.step, info.dt, collapse_fraction, first_dt, 100.0 * info.max_density_variation));
    }
    if (state_.time >= next_record - eps) {
      record();
      next_record += plan_.diagnostics_interval;
      if (plan_.diagnostics_interval > 0.0 && next_record <= state_.time)
        next_record = state_.time + plan_.diagnostics_interval;
    }
    if (plan_.snapshot_interval > 0.0 && state_.time >= next_snapshot - eps) {
      snapshot();
      snapshot_is_current = true;
      next_snapshot += plan_.snapshot_interval;
    }
    progress.update(state_.time, state_.step, particle_steps);
  }
  progress.finish();
  if (recorded_at != state_.time) record();
  if (!snapshot_is_current) snapshot();
  sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.steps = state_.step;
  sum.end_time = state_.time;
  sum.particles = state_.particles.size();
  sum.particle_steps_per_second = sum.wall_seconds > 0 ? particle_steps / sum.wall_seconds : 0.0;
  sum.neighbour_builds = state_.neighbours.builds();
  if (sum.min_dt > sum.max_dt) sum.min_dt = 0.0;
  const std::size_t particle_bytes = state_.particles.size() * (8 * sizeof(double) + sizeof(Kind));
  sum.bytes_per_particle =
      sum.particles ? (particle_bytes + state_.neighbours.bytes() + scheme_.bytes()) / sum.particles : 0;
  return sum;
}

}  // namespace gs
