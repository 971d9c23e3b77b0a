#include "shared/core/wall_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "shared/core/rng.hpp"

namespace pecman::core {
namespace {

Segment seg(double ax, double ay, double bx, double by) { return {Vec2(ax, ay), Vec2(bx, by)}; }

WallMap randomMap(Rng& rng, int walls, double size = 32.0, double cell = 1.0) {
  WallMap m(Box{Vec2(0, 0), Vec2(size, size)}, cell);
  for (int i = 0; i < walls; ++i) {
    const Vec2 a(rng.uniform(0, size), rng.uniform(0, size));
    const double ang = rng.uniform(0, 2 * M_PI), len = rng.uniform(0, 6);
    Vec2 b = a + len * Vec2(std::cos(ang), std::sin(ang));
    b.x() = std::clamp(b.x(), 0.0, size);
    b.y() = std::clamp(b.y(), 0.0, size);
    EXPECT_TRUE(m.addWall(Segment{a, b}).ok());
  }
  return m;
}

TEST(WallMap, AddRejectsNonFiniteAndOutside) {
  WallMap m(Box{Vec2(0, 0), Vec2(10, 10)});
  EXPECT_TRUE(m.addWall(seg(1, 1, 9, 9)).ok());
  EXPECT_FALSE(m.addWall(seg(1, 1, NAN, 9)).ok());
  EXPECT_FALSE(m.addWall(seg(1, 1, INFINITY, 9)).ok());
  auto r = m.addWall(seg(-1, 1, 5, 5));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("outside the bounds"), std::string::npos);
  EXPECT_EQ(m.size(), 1u);
}

TEST(WallMap, SegmentClearWithRadius) {
  WallMap m(Box{Vec2(0, 0), Vec2(10, 10)});
  ASSERT_TRUE(m.addWall(seg(5, 0, 5, 6)).ok());
  EXPECT_FALSE(m.segmentClear(Vec2(1, 3), Vec2(9, 3), 0.5));  // crosses
  EXPECT_TRUE(m.segmentClear(Vec2(1, 7), Vec2(9, 7), 0.5));   // passes 1 m above the end
  EXPECT_FALSE(m.segmentClear(Vec2(1, 7), Vec2(9, 7), 1.5));  // but not with 1.5 m
  EXPECT_TRUE(m.segmentClear(Vec2(1, 3), Vec2(4, 3), 0.5));
  EXPECT_FALSE(m.segmentClear(Vec2(1, 3), Vec2(4.6, 3), 0.5));
  EXPECT_TRUE(m.pointClear(Vec2(4, 3), 0.9));
  EXPECT_FALSE(m.pointClear(Vec2(4, 3), 1.1));
}

TEST(WallMap, EpochQueriesSkipOlderWalls) {
  WallMap m(Box{Vec2(0, 0), Vec2(10, 10)});
  ASSERT_TRUE(m.addWall(seg(5, 0, 5, 10)).ok());  // wall 0
  ASSERT_TRUE(m.addWall(seg(0, 5, 10, 5)).ok());  // wall 1
  EXPECT_FALSE(m.segmentClear(Vec2(1, 1), Vec2(9, 1), 0.1));
  EXPECT_TRUE(m.segmentClear(Vec2(1, 1), Vec2(9, 1), 0.1, 1));   // only wall 1
  EXPECT_FALSE(m.segmentClear(Vec2(1, 1), Vec2(1, 9), 0.1, 1));  // wall 1 blocks
  EXPECT_TRUE(m.segmentClear(Vec2(1, 1), Vec2(1, 9), 0.1, 2));   // nothing newer
}

// The grid index must agree with brute force (more than 8 walls uses the grid).
TEST(WallMap, GridAgreesWithBruteForce) {
  Rng rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    WallMap m = randomMap(rng, 60, 32.0, trial % 2 ? 0.7 : 2.0);
    for (int q = 0; q < 400; ++q) {
      const Vec2 a(rng.uniform(0, 32), rng.uniform(0, 32));
      const Vec2 b = a + Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3));
      const double r = rng.uniform(0, 1.5);
      bool brute = true;
      double nearest = INFINITY;
      for (const Segment& w : m.walls()) {
        brute &= segmentSegmentDistance(Segment{a, b}, w) >= r;
        nearest = std::min(nearest, pointSegmentDistance(a, w));
      }
      ASSERT_EQ(m.segmentClear(a, b, r), brute) << "trial " << trial << " query " << q;
      ASSERT_NEAR(m.nearestWallDistance(a), nearest, 1e-12);
      ASSERT_NEAR(m.nearestWallDistance(a, 0.5), std::min(nearest, 0.5), 1e-12);
    }
  }
}

TEST(WallMap, RayCastAgreesWithBruteForce) {
  Rng rng(5);
  WallMap m = randomMap(rng, 80);
  for (int q = 0; q < 2000; ++q) {
    const Vec2 o(rng.uniform(0, 32), rng.uniform(0, 32));
    const double ang = rng.uniform(0, 2 * M_PI);
    const Vec2 d(std::cos(ang), std::sin(ang));
    const double range = rng.uniform(0.5, 15);
    double best = INFINITY;
    for (const Segment& w : m.walls()) {
      if (auto t = raySegment(o, d, w); t && *t <= range) best = std::min(best, *t);
    }
    const auto hit = m.rayCast(o, d, range);
    if (std::isinf(best)) {
      ASSERT_FALSE(hit) << q;
    } else {
      ASSERT_TRUE(hit) << q;
      ASSERT_NEAR(hit->range, best, 1e-9) << q;
      ASSERT_LT(hit->wall, m.size());
    }
  }
}

TEST(WallMap, RayCastAxisAlignedAndBoundary) {
  WallMap m(Box{Vec2(0, 0), Vec2(10, 10)});
  ASSERT_TRUE(m.addWall(seg(8, 0, 8, 10)).ok());
  auto h = m.rayCast(Vec2(1, 5), Vec2(1, 0), 20);
  ASSERT_TRUE(h);
  EXPECT_DOUBLE_EQ(h->range, 7.0);
  EXPECT_FALSE(m.rayCast(Vec2(1, 5), Vec2(-1, 0), 20));
  EXPECT_FALSE(m.rayCast(Vec2(1, 5), Vec2(1, 0), 6.5));  // out of range
  EXPECT_FALSE(m.rayCast(Vec2(1, 5), Vec2(0, 1), 20));
}

TEST(WallMap, HugeBoundsUseCoarserCells) {
  WallMap m(Box{Vec2(0, 0), Vec2(90000, 90000)}, 0.1);
  EXPECT_GT(m.cellSize(), 40.0);
  ASSERT_TRUE(m.addWall(seg(10, 10, 80000, 10)).ok());
  EXPECT_FALSE(m.segmentClear(Vec2(50000, 0), Vec2(50000, 20), 0.5));
}

TEST(WallMap, WallsNearIsSortedUnique) {
  WallMap m(Box{Vec2(0, 0), Vec2(10, 10)});
  ASSERT_TRUE(m.addWall(seg(0, 0, 10, 10)).ok());
  ASSERT_TRUE(m.addWall(seg(0, 10, 10, 0)).ok());
  ASSERT_TRUE(m.addWall(seg(9, 0, 9, 1)).ok());
  std::vector<std::uint32_t> out;
  m.wallsNear(Box{Vec2(4, 4), Vec2(6, 6)}, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], 0u);
  EXPECT_EQ(out[1], 1u);
}

}  // namespace
}  // namespace pecman::core
