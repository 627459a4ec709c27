// Benchmark, not a test: the real job, the paper's B1-Q90 (cases/b1_q90.toml) at its resolution with the
// case file's options (porosity, drag, mixing-length stress, scaled smoothing length, the porous inflow
// and the imaginary-wall outflow), for one scheme and one thread count per invocation. The case starts
// with the water at the inflow velocity; the warm-up steps take it past the start, then the timed steps
// run. Prints particle-steps per second, wall seconds per simulated second, the projected hours for 45 s
// of flow, bytes per particle and the time per phase, and one line `bench_flume key=value ...` for
// bench/run_benchmarks.sh.
//
//   build/bench/bench_flume [--scheme wcsph|isph] [--threads N] [--warmup 200] [--steps 300] [--set key=value]...
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "config/case_file.hpp"

namespace {

struct Options {
  std::string scheme = "wcsph";
  int threads = 1, warmup = 200, steps = 300;
  std::vector<std::string> sets;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--scheme")
      o.scheme = v;
    else if (k == "--threads")
      o.threads = std::stoi(v);
    else if (k == "--warmup")
      o.warmup = std::stoi(v);
    else if (k == "--steps")
      o.steps = std::stoi(v);
    else if (k == "--set")
      o.sets.push_back(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  omp_set_num_threads(o.threads);
  std::vector<std::string> sets{"numerics.scheme=\"" + o.scheme + "\""};
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  const auto c = gs::config::CaseFile::load(std::string(GRAVELSPH_SOURCE_DIR) + "/cases/b1_q90.toml",
                                            gs::case_schema(), sets);
  gs::CaseSetup s = gs::set_up(c);
  gs::SimState& state = *s.state;
  gs::StepDriver driver(*s.scheme);
  driver.initialise(state);
  for (int i = 0; i < o.warmup; ++i) driver.step(state);
  driver.times().reset();
  const double t0 = state.time;
  const std::size_t builds0 = state.neighbours.builds();
  double particle_steps = 0.0;
  const auto w0 = std::chrono::steady_clock::now();
  for (int i = 0; i < o.steps; ++i) {
    driver.step(state);
    particle_steps += static_cast<double>(state.particles.size());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double simulated = state.time - t0, rate = particle_steps / seconds;
  const double wall_per_simulated = seconds / simulated, hours = 45.0 * wall_per_simulated / 3600.0;
  const std::size_t bytes = driver.bytes_per_particle(state);
  std::printf("B1-Q90, %s, l0 = %.4g m, %zu particles, %d thread%s: %d warm-up and %d timed steps from t = %.4g s\n",
              o.scheme.c_str(), state.discretisation.l0, state.particles.size(), o.threads, o.threads == 1 ? "" : "s",
              o.warmup, o.steps, t0);
  std::printf("  %.3g M particle-steps/s, dt %.3g s: %.3g wall s per simulated s, 45 s of flow in %.2f h\n",
              rate / 1e6, simulated / o.steps, wall_per_simulated, hours);
  std::printf("  %zu bytes per particle, %zu neighbour-list builds\n", bytes, state.neighbours.builds() - builds0);
  double phases = 0.0;
  for (std::size_t p = 0; p < gs::phase_names.size(); ++p) {
    const double t = driver.times().seconds(static_cast<gs::Phase>(p));
    phases += t;
    if (t > 0.0) std::printf("  %-36s %5.1f %%\n", std::string(gs::phase_names[p]).c_str(), 100.0 * t / seconds);
  }
  std::printf("  %-36s %5.1f %%\n", "fixes' end of step and the rest", 100.0 * (seconds - phases) / seconds);
  std::printf("bench_flume scheme=%s threads=%d particles=%zu rate=%.6g hours45=%.4g bytes=%zu\n", o.scheme.c_str(),
              o.threads, state.particles.size(), rate, hours, bytes);
  return 0;
}
