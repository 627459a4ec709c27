#pragma once
// The outlet's imaginary wall over the averaging window: its height H_ow (open_channel.csv) at the
// window's start and end, and whether it has settled. A fixed wall has; a controlled one
// (outflow.control = "auto") has when its control froze by the window's start: when the run's log notes
// the freeze by then, or when the window starts after the latest time the control can freeze (its first
// adjustment after outflow.spin_up). The flow is steady only when its wall has settled too: a wall still
// under control keeps changing the depth.
#include <filesystem>
#include <vector>

namespace gs {

struct OutletWall {
  bool controlled = false;
  double height_start = 0.0, height_end = 0.0;      // H_ow at the last record up to the window's start and end, m
  double change = 0.0;                              // height_end - height_start, m
  double last_change = 0.0, last_change_at = -1.0;  // the last step of H_ow up to the window's end (m) and its
                                                    // record's time (s); negative time: it never moved
  double frozen_at = -1.0;                          // when the control froze, s; negative: it did not (or fixed)
  bool settled = false;
};

// From the wall's height series (records t, h) and, for a controlled wall, the time its control froze
// (negative when the log notes no freeze) and the latest time it can freeze.
OutletWall outlet_wall(const std::vector<double>& t, const std::vector<double>& h, double window_start,
                       double window_end, bool controlled, double frozen_at, double latest_freeze);

// The time the controlled wall froze, from the run's log.txt; negative when the log notes no freeze.
double wall_freeze_time(const std::filesystem::path& log);

}  // namespace gs
