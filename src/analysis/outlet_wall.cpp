#include "analysis/outlet_wall.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "fixes/imaginary_wall_outflow.hpp"

namespace gs {

namespace {

// The height at the last record at or before `at` (the first record when all are later).
double height_at(const std::vector<double>& t, const std::vector<double>& h, double at) {
  if (t.empty()) return std::numeric_limits<double>::quiet_NaN();
  double value = h.front();
  for (std::size_t k = 0; k < t.size() && t[k] <= at + 1e-9; ++k) value = h[k];
  return value;
}

}  // namespace

OutletWall outlet_wall(const std::vector<double>& t, const std::vector<double>& h, double window_start,
                       double window_end, bool controlled, double frozen_at, double latest_freeze) {
  OutletWall w;
  w.controlled = controlled;
  w.height_start = height_at(t, h, window_start);
  w.height_end = height_at(t, h, window_end);
  w.change = w.height_end - w.height_start;
  for (std::size_t k = 1; k < t.size() && t[k] <= window_end + 1e-9; ++k)
    if (h[k] != h[k - 1]) {
      w.last_change = h[k] - h[k - 1];
      w.last_change_at = t[k];
    }
  w.frozen_at = controlled ? frozen_at : -1.0;
  w.settled =
      !controlled || (frozen_at >= 0.0 && frozen_at <= window_start + 1e-9) || window_start >= latest_freeze - 1e-9;
  return w;
}

double wall_freeze_time(const std::filesystem::path& log) {
  std::ifstream in(log);
  double at = -1.0;
  const std::string marker = " m at t = ";
  for (std::string line; std::getline(in, line);) {
    const auto start = line.find(wall_freeze_note);
    if (start == std::string::npos) continue;
    const auto t = line.find(marker, start + wall_freeze_note.size());
    if (t == std::string::npos) continue;
    try {
      at = std::stod(line.substr(t + marker.size()));
    } catch (const std::exception&) {
      continue;
    }
  }
  return at;
}

}  // namespace gs
