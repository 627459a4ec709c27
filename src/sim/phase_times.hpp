#pragma once
// Wall time spent in each phase of a step, for the benchmark and the run summary.
#include <array>
#include <chrono>
#include <string_view>

namespace gs {

// DensityFilter is WCSPH's; MeshTransfer and PressureSolve are ISPH's.
enum class Phase { Neighbours, DensityFilter, Rates, Integration, MeshTransfer, PressureSolve, Count };
inline constexpr std::array<std::string_view, static_cast<std::size_t>(Phase::Count)> phase_names{
    "neighbour search",
    "density filter",
    "pair forces and continuity",
    "integration and EOS",
    "particle-mesh transfer and assembly",
    "pressure solve"};

class PhaseTimes {
 public:
  using clock = std::chrono::steady_clock;
  // Charges the time since the previous mark() (or start()) to phase p.
  void start() { last_ = clock::now(); }
  void mark(Phase p) {
    const auto now = clock::now();
    seconds_[static_cast<std::size_t>(p)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  [[nodiscard]] double seconds(Phase p) const { return seconds_[static_cast<std::size_t>(p)]; }
  // Charges seconds spent elsewhere (an earlier part of a resumed run) to phase p.
  void add(Phase p, double seconds) { seconds_[static_cast<std::size_t>(p)] += seconds; }
  void reset() { seconds_.fill(0.0); }

 private:
  std::array<double, static_cast<std::size_t>(Phase::Count)> seconds_{};
  clock::time_point last_{};
};

}  // namespace gs
