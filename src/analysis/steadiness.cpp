#include "analysis/steadiness.hpp"

#include <cmath>

namespace gs {

BlockSteadiness block_steadiness(const std::vector<double>& t, const std::vector<double>& a,
                                 const std::vector<double>& b) {
  std::vector<double> start, mean_a, mean_b;
  for (std::size_t k = 0; k < t.size();) {
    const double t0 = t[k];
    double sa = 0.0, sb = 0.0;
    int n = 0;
    for (; k < t.size() && t[k] < t0 + block_span - 1e-9; ++k, ++n) {
      sa += a[k];
      sb += b[k];
    }
    if (!start.empty() && k == t.size() && t[k - 1] - t0 < 0.5 * block_span) break;
    start.push_back(t0);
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
