#pragma once
// Progress of a long run: a live line on a terminal, plain log lines otherwise.
// The rate and the time left come from the last few minutes of the run (`window`), not from its start,
// so that they follow a machine that gets busier or quieter, or a run that was paused.
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace gs::io {

class Progress {
 public:
  Progress(double t_end, bool terminal, double log_every_seconds = 30.0, double window = 300.0);
  // Reports simulated time t after `steps` steps that advanced `particle_steps` particle-steps in all.
  void update(double t, std::uint64_t steps, double particle_steps);
  void finish();

  // The line for simulated time t after `wall` seconds of this process (what update() prints).
  std::string line(double t, std::uint64_t steps, double particle_steps, double wall);

 private:
  using clock = std::chrono::steady_clock;
  struct Sample {
    double wall, t, particle_steps;
  };
  double t_end_, t_start_ = -1.0;
  bool terminal_;
  double every_, window_;
  clock::time_point start_, last_;
  bool drawn_ = false;
  // The latest samples, a ring; the oldest one still inside the window is the rate's reference.
  std::array<Sample, 64> samples_{};
  std::size_t count_ = 0, next_ = 0;
};

}  // namespace gs::io
