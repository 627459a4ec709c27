#pragma once
// Steadiness of a run's series at the measuring section (paper Section 5.1: the flow is steady when the
// changes of the water depth and of the depth-averaged velocity at X_m are under 2 %). The series are
// averaged over blocks of block_span seconds on a grid from their first sample, [t_0 + k span,
// t_0 + (k + 1) span); a change is the relative difference of a block's mean from the one before.
#include <limits>
#include <vector>

namespace gs {

inline constexpr double block_span = 5.0;           // s
inline constexpr double steadiness_tolerance = 0.02;  // Section 5.1

struct BlockSteadiness {
  // The start of the first block from which on every change is under the tolerance in both series;
  // -1 when the last change is not.
  double from = -1.0;
  // The last block's changes of a and of b (NaN with fewer than two blocks).
  double last_change_a = std::numeric_limits<double>::quiet_NaN(), last_change_b = last_change_a;
};

// a and b are sampled at the times t (increasing). A last block shorter than half the span (often the
// one snapshot at the end time) is left out: its mean is a sample, not a block's.
BlockSteadiness block_steadiness(const std::vector<double>& t, const std::vector<double>& a,
                                 const std::vector<double>& b);

}  // namespace gs
