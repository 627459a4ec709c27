// Neighbour search: the half pair list holds exactly the pairs a brute-force search finds, and the
// particles it reorders keep their ids; the pair loop hands each scaled pair the kernel of its mean
// smoothing length.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "equations/pair_loop.hpp"
#include "kernel/kernel.hpp"
#include "neighbours/neighbour_list.hpp"

namespace {

gs::ParticleSet random_particles(std::size_t n, double lx, double lz, unsigned seed, double wall_fraction = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, lx), uz(-0.3 * lz, lz), u01(0.0, 1.0);
  gs::ParticleSet ps;
  for (std::size_t i = 0; i < n; ++i) {
    const auto kind = u01(rng) < wall_fraction ? gs::Kind::Wall : gs::Kind::Fluid;
    ps.add(kind, ux(rng), uz(rng), 1.0, 1000.0);
    ps.u.back() = static_cast<double>(i);  // remembers the original index through the reordering
  }
  return ps;
}

using PairSet = std::set<std::pair<long, long>>;

PairSet brute_force(const gs::ParticleSet& ps, const gs::Domain& d, double radius) {
  PairSet s;
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (std::size_t b = a + 1; b < ps.size(); ++b) {
      if (ps.kind[a] == gs::Kind::Wall && ps.kind[b] == gs::Kind::Wall) continue;
      const double dx = d.wrap_dx(ps.x[a] - ps.x[b]), dz = d.wrap_dz(ps.z[a] - ps.z[b]);
      if (dx * dx + dz * dz < radius * radius) {
        const long ia = static_cast<long>(ps.u[a]), ib = static_cast<long>(ps.u[b]);
        s.insert({std::min(ia, ib), std::max(ia, ib)});
      }
    }
  return s;
}

// Pairs within radius (s_a + s_b)/2, with s = min(max_scale, 1/sqrt(phi)).
PairSet brute_force_scaled(const gs::ParticleSet& ps, const gs::Domain& d, double radius, double max_scale) {
  PairSet s;
  auto scale = [&](std::size_t i) { return std::min(max_scale, 1.0 / std::sqrt(ps.phi[i])); };
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (std::size_t b = a + 1; b < ps.size(); ++b) {
      if (ps.kind[a] == gs::Kind::Wall && ps.kind[b] == gs::Kind::Wall) continue;
      const double dx = d.wrap_dx(ps.x[a] - ps.x[b]), dz = ps.z[a] - ps.z[b], r = radius * 0.5 * (scale(a) + scale(b));
      if (dx * dx + dz * dz < r * r) {
        const long ia = static_cast<long>(ps.u[a]), ib = static_cast<long>(ps.u[b]);
        s.insert({std::min(ia, ib), std::max(ia, ib)});
      }
    }
  return s;
}

PairSet listed(const gs::NeighbourList& nl, const gs::ParticleSet& ps) {
  PairSet s;
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (auto n = nl.offsets()[a]; n < nl.offsets()[a + 1]; ++n) {
      const long ia = static_cast<long>(ps.u[a]), ib = static_cast<long>(ps.u[nl.partners()[n]]);
      EXPECT_TRUE(s.insert({std::min(ia, ib), std::max(ia, ib)}).second) << "pair listed twice";
    }
  return s;
}

// Records the pairs the pair loop hands the equations, by their first particle (one thread each).
struct PairKernelValues {
  static constexpr bool needs_W = true;
  struct Acc {};
  std::vector<std::vector<gs::Pair>> pairs_of;
  Acc begin(std::uint32_t) const { return {}; }
  void interact(Acc&, const gs::Pair& pr) { pairs_of[pr.a].push_back(pr); }
  void finish(std::uint32_t, const Acc&) {}
};

// With scaled smoothing lengths the loop builds each pair's kernel from 1/h_ab = (1/h) / s_ab: its W and F
// are those of a kernel made directly with h_ab = h (s_a + s_b)/2, coincident particles included.
template <class Kernel>
void expect_pair_kernel_of_mean_smoothing_length() {
  auto ps = random_particles(600, 0.5, 0.3, 7);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> porosity(0.15, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.phi[i] = porosity(rng);
  ps.add(gs::Kind::Fluid, ps.x[0], ps.z[0], 1.0, 1000.0, ps.phi[0]);  // on top of particle 0
  const double h = 0.012, max_scale = 1.0 / std::sqrt(0.22);
  gs::NeighbourList nl(2.0 * h, 0.1);
  nl.scale_smoothing_with_porosity(max_scale);
  nl.build(ps, gs::Domain{});
  PairKernelValues values{std::vector<std::vector<gs::Pair>>(ps.size())};
  gs::for_each_pair(nl, ps, gs::Domain{}, Kernel(h), values);
  std::vector<gs::Pair> pairs;
  for (const auto& of_a : values.pairs_of) pairs.insert(pairs.end(), of_a.begin(), of_a.end());
  ASSERT_GT(pairs.size(), 1000u);
  int coincident = 0;
  for (const gs::Pair& pr : pairs) {
    const double sab = 0.5 * (nl.smoothing_scale()[pr.a] + nl.smoothing_scale()[pr.b]);
    const Kernel direct(h * sab);
    const double r = std::sqrt(pr.r2);
    ASSERT_LT(r, direct.support());
    EXPECT_NEAR(pr.W, direct.W(r), 1e-12 * direct.W(0.0)) << "r = " << r << ", s_ab = " << sab;
    EXPECT_NEAR(pr.F, direct.F(r), 1e-12 * std::abs(direct.F(0.0))) << "r = " << r << ", s_ab = " << sab;
    if (pr.r2 == 0.0) ++coincident;
  }
  EXPECT_EQ(coincident, 1);
}

}  // namespace

TEST(PairLoop, ScaledPairsTakeTheCubicSplineOfTheirMeanSmoothingLength) {
  expect_pair_kernel_of_mean_smoothing_length<gs::CubicSpline>();
}

TEST(PairLoop, ScaledPairsTakeTheWendlandKernelOfTheirMeanSmoothingLength) {
  expect_pair_kernel_of_mean_smoothing_length<gs::WendlandC2>();
}

TEST(NeighbourList, MatchesBruteForce) {
  auto ps = random_particles(3000, 1.0, 0.5, 1, 0.2);
  const gs::Domain d{};
  gs::NeighbourList nl(0.03, 0.1);
  nl.build(ps, d);
  EXPECT_EQ(listed(nl, ps), brute_force(ps, d, nl.radius()));
}

TEST(NeighbourList, MatchesBruteForceWithPeriodicX) {
  auto ps = random_particles(3000, 1.0, 0.5, 2);
  const gs::Domain d{true, 0.0, 1.0};
  gs::NeighbourList nl(0.05, 0.1);
  nl.build(ps, d);
  const auto bf = brute_force(ps, d, nl.radius());
  EXPECT_EQ(listed(nl, ps), bf);
  // Pairs across the periodic boundary exist in this set, so the wrap is really exercised.
  bool across = false;
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (auto n = nl.offsets()[a]; n < nl.offsets()[a + 1]; ++n)
      across |= std::abs(ps.x[a] - ps.x[nl.partners()[n]]) > 0.5;
  EXPECT_TRUE(across);
}

TEST(NeighbourList, MatchesBruteForceWithPeriodicXAndZ) {
  auto ps = random_particles(3000, 1.0, 0.5, 5);
  for (double& z : ps.z) z = z < 0.0 ? z + 0.65 : z;  // all within the period [0, 0.65)
  const gs::Domain d{true, 0.0, 1.0, true, 0.0, 0.65};
  gs::NeighbourList nl(0.05, 0.1);
  nl.build(ps, d);
  EXPECT_EQ(listed(nl, ps), brute_force(ps, d, nl.radius()));
  bool across = false;
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (auto n = nl.offsets()[a]; n < nl.offsets()[a + 1]; ++n)
      across |= std::abs(ps.z[a] - ps.z[nl.partners()[n]]) > 0.3;
  EXPECT_TRUE(across);
}

TEST(NeighbourList, ScaledSmoothingMatchesBruteForceWithPairMeanRadius) {
  auto ps = random_particles(3000, 1.0, 0.5, 3, 0.2);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> porosity(0.15, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.phi[i] = porosity(rng);
  const gs::Domain d{true, 0.0, 1.0};
  gs::NeighbourList nl(0.03, 0.1);
  nl.scale_smoothing_with_porosity(1.0 / std::sqrt(0.22));  // phi below 0.22 is capped
  nl.build(ps, d);
  EXPECT_EQ(listed(nl, ps), brute_force_scaled(ps, d, nl.radius(), 1.0 / std::sqrt(0.22)));
  ASSERT_EQ(nl.smoothing_scale().size(), ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    EXPECT_DOUBLE_EQ(nl.smoothing_scale()[i], std::min(1.0 / std::sqrt(0.22), 1.0 / std::sqrt(ps.phi[i])));
}

TEST(NeighbourList, SortsParticlesByCell) {
  auto ps = random_particles(2000, 1.0, 1.0, 3);
  gs::NeighbourList nl(0.05, 0.0);
  nl.build(ps, gs::Domain{});
  // Column by column in x: the x coordinate of the cell never decreases along the array.
  const double w = nl.radius();
  const double xmin = *std::min_element(ps.x.begin(), ps.x.end());
  for (std::size_t i = 1; i < ps.size(); ++i)
    EXPECT_LE(std::floor((ps.x[i - 1] - xmin) / w), std::floor((ps.x[i] - xmin) / w));
}

TEST(NeighbourList, ParticlesKeepTheirIdsThroughARebuild) {
  auto ps = random_particles(2000, 1.0, 1.0, 6, 0.2);
  ASSERT_EQ(ps.next_id, 2000u);
  // Before any build, particle i has id i; random_particles stores i in u as well.
  std::vector<std::array<double, 3>> by_id(ps.size());  // x, z, u of each id
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ASSERT_EQ(ps.id[i], i);
    by_id[i] = {ps.x[i], ps.z[i], ps.u[i]};
  }
  ps.kind[17] = gs::Kind::Removed;  // dropped by the build, with its id
  gs::NeighbourList nl(0.05, 0.0);
  nl.build(ps, gs::Domain{});
  ASSERT_EQ(ps.size(), 1999u);
  ASSERT_EQ(ps.id.size(), ps.size());
  bool reordered = false;
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::uint32_t id = ps.id[i];
    ASSERT_LT(id, by_id.size());
    EXPECT_NE(id, 17u);
    EXPECT_TRUE(seen.insert(id).second) << "id " << id << " twice";
    EXPECT_EQ((std::array<double, 3>{ps.x[i], ps.z[i], ps.u[i]}), by_id[id]) << "particle " << i << ", id " << id;
    reordered = reordered || id != i;
  }
  EXPECT_TRUE(reordered) << "the build should reorder the particles";
  EXPECT_EQ(ps.next_id, 2000u) << "a build gives no ids";
}

TEST(NeighbourList, BlocksWriteOnlyToThemselvesAndTheNext) {
  auto ps = random_particles(5000, 2.0, 0.3, 4);
  const gs::Domain d{true, 0.0, 2.0};
  gs::NeighbourList nl(0.04, 0.1);
  nl.build(ps, d);
  const auto& blocks = nl.block_begin();
  const std::size_t nb = blocks.size() - 1;
  ASSERT_GE(nb, 4u);
  ASSERT_EQ(nb % 2, 0u);
  auto block_of = [&](std::uint32_t i) {
    return static_cast<std::size_t>(std::upper_bound(blocks.begin(), blocks.end(), i) - blocks.begin() - 1);
  };
  for (std::uint32_t a = 0; a < ps.size(); ++a)
    for (auto n = nl.offsets()[a]; n < nl.offsets()[a + 1]; ++n) {
      const std::size_t ka = block_of(a), kb = block_of(nl.partners()[n]);
      EXPECT_TRUE(kb == ka || kb == (ka + 1) % nb) << "pair from block " << ka << " into block " << kb;
    }
}

TEST(NeighbourList, RebuildRequestedOnlyAfterHalfSkin) {
  auto ps = random_particles(100, 1.0, 1.0, 5);
  gs::NeighbourList nl(0.1, 0.2);  // skin 0.02: rebuild once particles may have moved 0.01
  EXPECT_TRUE(nl.needs_rebuild());
  nl.build(ps, gs::Domain{});
  EXPECT_FALSE(nl.needs_rebuild());
  nl.add_displacement(0.004);
  EXPECT_FALSE(nl.needs_rebuild());
  nl.add_displacement(0.004);
  EXPECT_TRUE(nl.needs_rebuild());  // 0.008 moved + 0.004 expected next > 0.01
}

TEST(NeighbourList, CandidatesCoverEveryParticleWithinSupport) {
  auto ps = random_particles(2000, 1.0, 1.0, 6);
  const gs::Domain d{true, 0.0, 1.0};
  gs::NeighbourList nl(0.05, 0.1);
  nl.build(ps, d);
  for (const auto& pt : {std::array<double, 2>{0.01, 0.5}, {0.99, 0.2}, {0.5, -0.2}, {0.37, 0.73}}) {
    std::set<std::uint32_t> found, expected;
    nl.for_each_candidate(pt[0], pt[1], d, [&](std::uint32_t b) { found.insert(b); });
    for (std::uint32_t b = 0; b < ps.size(); ++b) {
      const double dx = d.wrap_dx(ps.x[b] - pt[0]), dz = ps.z[b] - pt[1];
      if (dx * dx + dz * dz < nl.support() * nl.support()) expected.insert(b);
    }
    for (auto b : expected) EXPECT_TRUE(found.count(b)) << "missed particle " << b;
  }
}

TEST(NeighbourList, PeriodicShorterThanThreeCellsIsAnError) {
  auto ps = random_particles(10, 0.1, 0.1, 7);
  gs::NeighbourList nl(0.05, 0.0);
  EXPECT_THROW(nl.build(ps, gs::Domain{true, 0.0, 0.1}), std::invalid_argument);
}
