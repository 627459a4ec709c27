#include "io/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gs::io {

namespace {
std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const auto s = static_cast<long>(seconds + 0.5);
  return fmt::format("{:02}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}
}  // namespace

Progress::Progress(double t_end, bool terminal, double log_every_seconds, double window)
    : t_end_(t_end),
      terminal_(terminal),
      every_(terminal ? 0.5 : log_every_seconds),
      window_(window),
      start_(clock::now()),
      last_(start_) {}

std::string Progress::line(double t, std::uint64_t steps, double particle_steps, double wall) {
  if (t_start_ < 0) t_start_ = t;
  // The reference: the oldest sample inside the window; the latest one if all are older (after a
  // pause); the start of this process before the first.
  Sample ref{0.0, t_start_, 0.0};
  for (std::size_t k = 0; k < count_; ++k) {
    ref = samples_[(next_ + samples_.size() - count_ + k) % samples_.size()];
    if (wall - ref.wall <= window_) break;
  }
  samples_[next_] = {wall, t, particle_steps};
  next_ = (next_ + 1) % samples_.size();
  count_ = std::min(count_ + 1, samples_.size());
  const double span = wall - ref.wall, advanced = t - ref.t;
  const double rate = span > 0 ? (particle_steps - ref.particle_steps) / span : NAN;
  const double left = span > 0 && advanced > 0 ? (t_end_ - t) * span / advanced : NAN;
  return fmt::format("t = {:.4f} s ({:5.1f} %)  step {}  {:.3g} M particle-steps/s  elapsed {}  left {}", t,
                     100.0 * std::min(1.0, t / t_end_), steps, rate / 1e6, clock_text(wall), clock_text(left));
}

void Progress::update(double t, std::uint64_t steps, double particle_steps) {
  const auto now = clock::now();
  if (t_start_ < 0) t_start_ = t;
  if (std::chrono::duration<double>(now - last_).count() < every_) return;
  last_ = now;
  const std::string text = line(t, steps, particle_steps, std::chrono::duration<double>(now - start_).count());
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K", text.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace gs::io
