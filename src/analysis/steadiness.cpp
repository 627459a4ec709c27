#include "analysis/steadiness.hpp"

#include <cmath>

namespace gs {

BlockSteadiness block_steadiness(const std::vector<double>& t, const std::vector<double>& a,
                                 const std::vector<double>& b) {
  std::vector<double> start, mean_a, mean_b;
  // A snapshot is written at the first step at or after its time, so its time runs a little late: the
  // blocks stay on their grid, and a snapshot moved back by half the mean sampling interval falls in the
  // block of its nominal time.
  const double margin = t.size() > 1 ? 0.5 * (t.back() - t.front()) / static_cast<double>(t.size() - 1) : 0.0;
  auto block_of = [&](std::size_t k) { return std::floor((t[k] - t.front() + margin) / block_span); };
  for (std::size_t k = 0; k < t.size();) {
    const double block = block_of(k);
    const std::size_t first = k;
    double sa = 0.0, sb = 0.0;
    int n = 0;
    for (; k < t.size() && block_of(k) == block; ++k, ++n) {
      sa += a[k];
      sb += b[k];
    }
    if (!start.empty() && k == t.size() && t[k - 1] - t[first] < 0.5 * block_span) break;
    start.push_back(t.front() + block * block_span);
    mean_a.push_back(sa / n);
    mean_b.push_back(sb / n);
  }
  BlockSteadiness s;
  for (std::size_t k = 1; k < start.size(); ++k) {
    s.last_change_a = std::abs(mean_a[k] - mean_a[k - 1]) / std::abs(mean_a[k - 1]);
    s.last_change_b = std::abs(mean_b[k] - mean_b[k - 1]) / std::abs(mean_b[k - 1]);
    if (!(s.last_change_a < steadiness_tolerance && s.last_change_b < steadiness_tolerance))
      s.from = -1.0;
    else if (s.from < 0.0)
      s.from = start[k - 1];
  }
  return s;
}

}  // namespace gs
