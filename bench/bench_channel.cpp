// Benchmark, not a test: the porous path (layered bed, drag, turbulence, scaled smoothing length) on
// the uniform channel of cases/b1_q90_uniform.toml. Prints particle-steps per second for 1 and 2
// threads and where the time goes. Each repetition sets the case up afresh and warms it up; the
// best repetition is reported (the machine is a shared virtual machine). A step is the scheme's and then
// the fixes' end of step, as in a run (`--set 'shifting.type="optimised"'` times the particle shifting).
//
//   build/bench/bench_channel [--steps 2000] [--warmup 500] [--repeat 3] [--set key=value]...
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
  int steps = 2000, warmup = 500, repeat = 3;
  std::vector<std::string> sets;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--steps")
      o.steps = std::stoi(v);
    else if (k == "--warmup")
      o.warmup = std::stoi(v);
    else if (k == "--repeat")
      o.repeat = std::stoi(v);
    else if (k == "--set")
      o.sets.push_back(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return o;
}

struct Result {
  double rate = 0.0, seconds = 1e300;
  gs::PhaseTimes times;
  std::size_t particles = 0, builds = 0;
};

Result run(const Options& o, const gs::config::CaseFile& c, int threads) {
  omp_set_num_threads(threads);
  Result best;
  for (int rep = 0; rep < o.repeat; ++rep) {
    gs::CaseSetup s = gs::set_up(c);
    gs::StepDriver driver(*s.scheme);
    driver.initialise(*s.state);
    auto step = [&] { driver.step(*s.state); };
    for (int i = 0; i < o.warmup; ++i) step();
    driver.times().reset();
    const std::size_t builds0 = s.state->neighbours.builds();
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < o.steps; ++i) step();
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sec >= best.seconds) continue;
    const std::size_t n = s.state->particles.size();
    best = {static_cast<double>(n) * o.steps / sec, sec, driver.times(), n, s.state->neighbours.builds() - builds0};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::vector<std::string> sets{"flow.initial_velocity=\"column\""};  // a sheared flow from the first step
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  const auto c = gs::config::CaseFile::load(std::string(GRAVELSPH_SOURCE_DIR) + "/cases/b1_q90_uniform.toml",
                                            gs::case_schema(), sets);
  std::printf("uniform channel B1-Q90 from the column profile, %d warm-up steps, best of %d x %d timed steps\n",
              o.warmup, o.repeat, o.steps);
  for (const auto& s : o.sets) std::printf("  --set %s\n", s.c_str());
  double rate1 = 0.0;
  for (int threads : {1, 2}) {
    const Result r = run(o, c, threads);
    if (threads == 1) rate1 = r.rate;
    std::printf("\n%d thread%s: %zu particles, %.3f s, %.3g M particle-steps/s", threads, threads > 1 ? "s" : "",
                r.particles, r.seconds, r.rate / 1e6);
    if (threads > 1) std::printf(" (x%.2f over 1 thread)", r.rate / rate1);
    std::printf(", %zu neighbour-list builds\n", r.builds);
    double phases = 0.0;
    for (std::size_t p = 0; p < gs::phase_names.size(); ++p) {
      const double t = r.times.seconds(static_cast<gs::Phase>(p));
      phases += t;
      std::printf("  %-28s %6.1f %%\n", std::string(gs::phase_names[p]).c_str(), 100.0 * t / r.seconds);
    }
    std::printf("  %-28s %6.1f %%\n", "fixes (e.g. shifting)", 100.0 * (r.seconds - phases) / r.seconds);
  }
  return 0;
}
