// The counts in the program's messages take the singular for exactly one.
#include <gtest/gtest.h>

#include "io/counted.hpp"

TEST(Counted, OneTakesTheSingularAndEveryOtherCountThePlural) {
  EXPECT_EQ(gs::io::counted(1, "thread"), "1 thread");
  EXPECT_EQ(gs::io::counted(2, "thread"), "2 threads");
  EXPECT_EQ(gs::io::counted(0, "snapshot"), "0 snapshots");
  EXPECT_EQ(gs::io::counted(1000000, "step"), "1000000 steps");
}

TEST(Counted, AGivenPluralReplacesTheAddedS) {
  EXPECT_EQ(gs::io::counted(1, "entry", "entries"), "1 entry");
  EXPECT_EQ(gs::io::counted(3, "entry", "entries"), "3 entries");
}
