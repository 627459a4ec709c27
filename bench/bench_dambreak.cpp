// Benchmark, not a test: the WCSPH predictor-corrector on a dam break of about 100,000 particles.
// Prints particle-steps per second for 1 and 2 threads (one step = one full predictor-corrector
// step, two passes over the pairs), where the time goes, and the memory per particle.
//
// Each thread count is timed --repeat times on the same warmed-up state; the best is reported
// (the machine is a shared virtual machine whose speed varies from second to second).
//
//   build/bench/bench_dambreak [--particles-per-a 220] [--steps 100] [--warmup 300] [--repeat 3] [--threads N]
// (--threads N: that thread count alone; the last line, `bench_dambreak key=value ...`, is for
// bench/run_benchmarks.sh).
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "geometry/presets.hpp"
#include "sim/step_driver.hpp"
#include "wcsph/wcsph_scheme.hpp"

namespace {

struct Options {
  int per_a = 220, steps = 100, warmup = 300, repeat = 3, threads = 0;  // threads 0: 1, then 2
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const int v = std::stoi(argv[i + 1]);
    if (k == "--particles-per-a")
      o.per_a = v;
    else if (k == "--steps")
      o.steps = v;
    else if (k == "--warmup")
      o.warmup = v;
    else if (k == "--repeat")
      o.repeat = v;
    else if (k == "--threads")
      o.threads = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return o;
}

struct Result {
  double rate, seconds;
  gs::PhaseTimes times;
  std::size_t particles, bytes, builds;
  double pairs_per_particle;
};

Result run(const Options& o, int threads) {
  omp_set_num_threads(threads);
  const double a = 0.05715, l0 = a / o.per_a;
  gs::FluidProperties fluid;
  auto layout = gs::dam_break_layout({a, 2 * a, 5 * a, 2.5 * a}, {l0, 3}, fluid);
  gs::Discretisation disc{l0, 1.2 * l0, gs::KernelType::CubicSpline};
  gs::SimState state(std::move(layout.particles), layout.domain, fluid, disc, 0.1);
  gs::wcsph::Parameters params;
  params.c0 = 10.0 * layout.reference_speed;
  gs::wcsph::WcsphScheme scheme(params);
  gs::StepDriver driver(scheme);
  driver.initialise(state);
  for (int i = 0; i < o.warmup; ++i) driver.step(state);  // the column is moving when timing starts
  Result best{};
  best.seconds = 1e300;
  for (int rep = 0; rep < o.repeat; ++rep) {
    // The same state each time (a state with fixes is not copyable; this one has none).
    gs::SimState trial(state.particles, state.domain, state.fluid, state.discretisation, 0.1);
    trial.neighbours = state.neighbours;
    trial.time_step = state.time_step;
    trial.time = state.time;
    trial.step = state.step;
    gs::wcsph::WcsphScheme s2 = scheme;
    gs::StepDriver d2(s2, driver);
    d2.times().reset();
    const std::size_t builds0 = trial.neighbours.builds();
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < o.steps; ++i) d2.step(trial);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s >= best.seconds) continue;
    const std::size_t n = trial.particles.size();
    const std::size_t bytes = d2.bytes_per_particle(trial) * n;
    best = {static_cast<double>(n) * o.steps / s,
            s,
            d2.times(),
            n,
            bytes / n,
            trial.neighbours.builds() - builds0,
            static_cast<double>(trial.neighbours.pair_count()) / static_cast<double>(n)};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::printf("dam break, a/l0 = %d, h = 1.2 l0, cubic spline, %d warm-up steps, best of %d x %d timed steps\n",
              o.per_a, o.warmup, o.repeat, o.steps);
  double rate1 = 0.0;
  const std::vector<int> counts = o.threads > 0 ? std::vector<int>{o.threads} : std::vector<int>{1, 2};
  for (int threads : counts) {
    const Result r = run(o, threads);
    if (threads == 1) rate1 = r.rate;
    std::printf("\n%d thread%s: %zu particles, %.3f s, %.3g M particle-steps/s", threads, threads > 1 ? "s" : "",
                r.particles, r.seconds, r.rate / 1e6);
    if (threads > 1) std::printf(" (x%.2f over 1 thread)", r.rate / rate1);
    std::printf("\n  memory %zu bytes per particle, %zu neighbour-list builds, %.2f listed pairs per particle\n",
                r.bytes, r.builds, r.pairs_per_particle);
    for (std::size_t p = 0; p < gs::phase_names.size(); ++p)
      std::printf("  %-28s %6.1f %%\n", std::string(gs::phase_names[p]).c_str(),
                  100.0 * r.times.seconds(static_cast<gs::Phase>(p)) / r.seconds);
    std::printf("bench_dambreak threads=%d particles=%zu rate=%.6g bytes=%zu\n", threads, r.particles, r.rate, r.bytes);
  }
  return 0;
}
