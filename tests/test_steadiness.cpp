// Steadiness by 5 s blocks (Section 5.1's 2 %): a flow steady from a block on, one that changes later,
// the lone snapshot at the end time, which is a sample and not a block, and blocks that keep to their
// grid when the snapshots run late.
#include <gtest/gtest.h>

#include <vector>

#include "analysis/steadiness.hpp"

namespace {

struct Series {
  std::vector<double> t, a, b;
};

// Snapshots every 0.5 s from 0 to end (inclusive), a = depth_at(t), b = 1.
template <class F>
Series sampled(double end, F depth_at) {
  Series s;
  for (int k = 0; 0.5 * k <= end + 1e-12; ++k) {
    s.t.push_back(0.5 * k);
    s.a.push_back(depth_at(0.5 * k));
    s.b.push_back(1.0);
  }
  return s;
}

TEST(BlockSteadiness, SteadyFromTheBlockAfterTheLastLargeChange) {
  // A depth falling 10 % a block until 10 s, then constant.
  const Series s = sampled(30.0, [](double t) { return t < 10.0 ? 1.0 - 0.1 * static_cast<int>(t / 5.0) : 0.8; });
  const gs::BlockSteadiness st = gs::block_steadiness(s.t, s.a, s.b);
  EXPECT_DOUBLE_EQ(st.from, 10.0);
  EXPECT_DOUBLE_EQ(st.last_change_a, 0.0);
  EXPECT_DOUBLE_EQ(st.last_change_b, 0.0);
}

TEST(BlockSteadiness, ALateChangeOverTheToleranceMeansNotSteady) {
  const Series s = sampled(30.0, [](double t) { return t < 25.0 ? 1.0 : 1.03; });
  const gs::BlockSteadiness st = gs::block_steadiness(s.t, s.a, s.b);
  EXPECT_LT(st.from, 0.0);
  EXPECT_NEAR(st.last_change_a, 0.03, 1e-12);
}

TEST(BlockSteadiness, TheLoneSnapshotAtTheEndIsNotABlock) {
  // Blocks 0-5, ..., 25-30 of ten snapshots each, and the snapshot at t = 30 alone, far off.
  const Series s = sampled(30.0, [](double t) { return t < 30.0 ? 1.0 : 2.0; });
  const gs::BlockSteadiness st = gs::block_steadiness(s.t, s.a, s.b);
  EXPECT_DOUBLE_EQ(st.from, 0.0);
  EXPECT_DOUBLE_EQ(st.last_change_a, 0.0);
}

TEST(BlockSteadiness, BlocksKeepToTheirGridWhenTheSnapshotsRunLate) {
  // Snapshots every 0.5 s, each written a little later than its time (the first step after it), by up
  // to 1e-4 s; a depth alternating by 10 % between the blocks 0-5, 5-10, ... A block chained from its
  // first snapshot takes an eleventh one when that one ran later than the next block's last, and the
  // blocks drift out of phase with the alternation (here from 20.5 s on).
  Series s;
  for (int k = 0; k <= 60; ++k) {
    const double nominal = 0.5 * k;
    s.t.push_back(nominal + 1e-4 * ((3 * k) % 7) / 6.0);
    s.a.push_back(static_cast<int>(nominal / 5.0) % 2 == 0 ? 1.0 : 1.1);
    s.b.push_back(1.0);
  }
  const gs::BlockSteadiness st = gs::block_steadiness(s.t, s.a, s.b);
  EXPECT_LT(st.from, 0.0);
  EXPECT_NEAR(st.last_change_a, 0.1, 1e-12);  // the block 25-30 at 1.1 after 20-25 at 1.0
}

}  // namespace
