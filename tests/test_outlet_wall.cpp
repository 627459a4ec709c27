// The outlet wall over the averaging window: settled when fixed or when its control froze before the
// window; still moving otherwise. The flow is steady only with a settled wall.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/outlet_wall.hpp"

namespace {

// A controlled wall rising 1 mm per second up to its freeze at t = 12 s, then constant.
struct Series {
  std::vector<double> t, h;
  Series() {
    for (int k = 0; k <= 40; ++k) {
      t.push_back(0.5 * k);
      h.push_back(0.12 + 0.001 * std::min(0.5 * k, 12.0));
    }
  }
};

}  // namespace

TEST(AnalysisOutletWall, AControlThatFrozeBeforeTheWindowHasSettled) {
  const Series s;
  const gs::OutletWall w = gs::outlet_wall(s.t, s.h, 15.0, 20.0, true, 12.0, 26.0);
  EXPECT_TRUE(w.settled);
  EXPECT_NEAR(w.change, 0.0, 1e-15);
  EXPECT_NEAR(w.height_end, 0.132, 1e-12);
}

TEST(AnalysisOutletWall, AControlStillActiveInTheWindowHasNotSettled) {
  const Series s;
  // The window 10-20 s: the wall rose from 0.130 to 0.132 m in it and froze at 12 s, after its start.
  const gs::OutletWall late = gs::outlet_wall(s.t, s.h, 10.0, 20.0, true, 12.0, 26.0);
  EXPECT_FALSE(late.settled);
  EXPECT_NEAR(late.change, 0.002, 1e-12);
  EXPECT_NEAR(late.last_change, 0.0005, 1e-12);  // its last step, at its freeze
  EXPECT_DOUBLE_EQ(late.last_change_at, 12.0);
  // A control the log notes no freeze of has not settled, even where its height did not change in the
  // window, unless the window starts after the latest time it can freeze.
  EXPECT_FALSE(gs::outlet_wall(s.t, s.h, 15.0, 20.0, true, -1.0, 26.0).settled);
  EXPECT_TRUE(gs::outlet_wall(s.t, s.h, 15.0, 20.0, true, -1.0, 14.0).settled);
}

TEST(AnalysisOutletWall, AFixedWallHasSettled) {
  const std::vector<double> t{0.0, 1.0, 2.0}, h{0.1, 0.1, 0.1};
  EXPECT_TRUE(gs::outlet_wall(t, h, 0.5, 2.0, false, -1.0, 0.0).settled);
}

TEST(AnalysisOutletWall, TheFreezeTimeIsReadFromTheLog) {
  const auto dir = std::filesystem::temp_directory_path() / "gravelsph_outlet_wall_log";
  std::filesystem::create_directories(dir);
  const auto log = dir / "log.txt";
  std::ofstream(log) << "set-up: open channel\n"
                        "imaginary wall: H_ow frozen at 0.1734 m at t = 17.0123 s (end of the spin-up); the surface "
                        "fell 1.0 mm\nend: t = 20 s\n";
  EXPECT_DOUBLE_EQ(gs::wall_freeze_time(log), 17.0123);
  std::ofstream(log) << "set-up: open channel\nend: t = 20 s\n";
  EXPECT_LT(gs::wall_freeze_time(log), 0.0);
  std::filesystem::remove_all(dir);
}
