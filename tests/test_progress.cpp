// The progress line of a long run (io/progress.hpp): its rate and time left follow the last minutes of
// the run, so that a pause (a suspended job, a busy machine) does not skew them for the rest of it.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "io/progress.hpp"

namespace {

struct Parsed {
  double rate = 0.0;  // M particle-steps/s
  long left = -1;     // s
};

Parsed parse(const std::string& line) {
  Parsed p;
  const auto r = line.find("step ");
  const auto m = line.find(" M particle-steps/s");
  const auto at = line.rfind(' ', m - 1);
  p.rate = std::stod(line.substr(at + 1, m - at - 1));
  int hh = 0, mm = 0, ss = 0;
  if (std::sscanf(line.c_str() + line.find("left ") + 5, "%d:%d:%d", &hh, &mm, &ss) == 3)
    p.left = hh * 3600 + mm * 60 + ss;
  EXPECT_NE(r, std::string::npos) << line;
  return p;
}

}  // namespace

// 0.1 s of flow and 2 M particle-steps every 30 s of wall time, for 10 minutes; a pause of an hour; then
// 10 minutes more at the same pace. The rate stays 0.0667 M/s and the time left follows the pace.
TEST(Progress, RateAndTimeLeftFollowTheRecentPaceAfterAPause) {
  gs::io::Progress p(100.0, false, 30.0, 300.0);
  double wall = 0.0, t = 0.0, ps = 0.0;
  std::uint64_t steps = 0;
  auto advance = [&](int reports) {
    std::string line;
    for (int i = 0; i < reports; ++i) {
      wall += 30.0;
      t += 0.1;
      ps += 2e6;
      steps += 100;
      line = p.line(t, steps, ps, wall);
    }
    return line;
  };
  const Parsed before = parse(advance(20));
  EXPECT_NEAR(before.rate, 2.0 / 30.0, 1e-3);
  EXPECT_NEAR(before.left, (100.0 - t) / 0.1 * 30.0, 2.0);
  wall += 3600.0;  // suspended
  const Parsed just_after = parse(advance(1));
  EXPECT_LT(just_after.rate, 0.01);  // the interval with the pause in it
  const Parsed after = parse(advance(20));
  EXPECT_NEAR(after.rate, 2.0 / 30.0, 1e-3);
  EXPECT_NEAR(after.left, (100.0 - t) / 0.1 * 30.0, 2.0);
}

// Before any earlier report the rate is that since the start of the process.
TEST(Progress, FirstReportUsesTheStartOfTheProcess) {
  gs::io::Progress p(10.0, false);
  const Parsed first = parse(p.line(1.0, 10, 4e6, 2.0));
  EXPECT_NEAR(first.rate, 2.0, 1e-9);
}
