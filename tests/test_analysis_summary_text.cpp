// The analysis's lines for the terminal print no stand-in value: a flow never steady names no start
// time, a value not computed reads "n/a".
#include <gtest/gtest.h>

#include <limits>

#include "analysis/open_channel_analysis.hpp"

TEST(AnalysisSummaryText, NamesNoPlaceholderValues) {
  gs::OpenChannelAnalysis a;
  a.case_name = "b1_q90";
  a.scheme = "wcsph";
  a.window_start = 10.0;
  a.window_end = 20.0;
  a.snapshots = 21;
  a.steady_from = -1.0;  // never steady
  const double nan = std::numeric_limits<double>::quiet_NaN();
  a.depth_change = a.velocity_change = a.column_depth = a.experiment_depth = a.rmse_u_free = nan;
  a.outlet.controlled = true;
  a.outlet.frozen_at = -1.0;
  a.outlet.height_end = 0.17;
  a.outlet.change = 0.004;
  const std::string text = gs::describe(a);
  EXPECT_EQ(text.find("-1"), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  EXPECT_NE(text.find("not steady"), std::string::npos) << text;
  EXPECT_NE(text.find("still under control"), std::string::npos) << text;
}
