#include "central/mapping/wall_diff.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "shared/core/rng.hpp"

namespace pecman::mapping {
namespace {

using core::Segment;
using core::Vec2;

Segment seg(double ax, double ay, double bx, double by) {
  return {Vec2(ax, ay), Vec2(bx, by)};
}

void expectSeg(const Segment& got, const Segment& want, double tol = 1e-9) {
  EXPECT_LT(core::dist(got.a, want.a), tol) << got.a.transpose() << " vs " << want.a.transpose();
  EXPECT_LT(core::dist(got.b, want.b), tol) << got.b.transpose() << " vs " << want.b.transpose();
}

// The coverage definition of wall_diff.hpp, written independently.
bool coveredBy(const Vec2& p, const Segment& s, const Segment& k, const DiffParams& dp) {
  const Vec2 ds = s.b - s.a, dk = k.b - k.a;
  if (dk.norm() < 1e-12) return false;
  const double sin_angle = std::abs(core::cross(ds, dk)) / (ds.norm() * dk.norm());
  if (sin_angle > std::sin(dp.max_angle)) return false;
  const double t = (p - k.a).dot(dk) / dk.squaredNorm();
  const double lateral = std::abs(core::cross(dk, p - k.a)) / dk.norm();
  return t >= -1e-12 && t <= 1 + 1e-12 && lateral <= dp.tolerance + 1e-12;
}

TEST(WallDiff, CoveredNewAndPartlyCovered) {
  const DiffParams dp;  // tolerance, min_length, overlap 0.1; 20 degrees
  const std::vector<Segment> known = {seg(0, 0, 10, 0)};
  // Within 5 cm of a known wall: nothing new.
  EXPECT_TRUE(diffWalls(known, std::vector<Segment>{seg(1, 0.05, 9, 0.05)}, dp).empty());
  // Far away: returned unchanged, bit for bit.
  const Segment far = seg(0.1, 3.3, 7.7, 5.5);
  auto fresh = diffWalls(known, std::vector<Segment>{far}, dp);
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_EQ(fresh[0].a, far.a);
  EXPECT_EQ(fresh[0].b, far.b);
  // Extends the known wall: the new part, reaching 0.1 m back over the old end.
  auto ext = diffWalls(known, std::vector<Segment>{seg(5, 0.02, 15, 0.02)}, dp);
  ASSERT_EQ(ext.size(), 1u);
  expectSeg(ext[0], seg(9.9, 0.02, 15, 0.02));
}

TEST(WallDiff, SplitsAroundACoveredMiddle) {
  const DiffParams dp;
  auto out = diffWalls(std::vector<Segment>{seg(3, 0.03, 6, -0.03)},
                       std::vector<Segment>{seg(0, 0, 10, 0)}, dp);
  ASSERT_EQ(out.size(), 2u);
  // The band ends are perpendicular to the (slightly tilted) known wall: 0.6 mm shift.
  expectSeg(out[0], seg(0, 0, 3.1, 0), 1e-3);
  expectSeg(out[1], seg(5.9, 0, 10, 0), 1e-3);
}

TEST(WallDiff, ObliqueWallsDoNotCover) {
  const DiffParams dp;
  // A crossing wall and a corner: the new wall stays whole (no gap at the joint).
  const std::vector<Segment> known = {seg(5, -3, 5, 3), seg(0, 0, 0, 4)};
  auto out = diffWalls(known, std::vector<Segment>{seg(0, 0, 10, 0)}, dp);
  ASSERT_EQ(out.size(), 1u);
  expectSeg(out[0], seg(0, 0, 10, 0));
  // 10 degrees is parallel enough at the default 20, not at 5.
  const double a = 10.0 * M_PI / 180.0;
  const std::vector<Segment> tilted = {
      seg(-0.5 * std::cos(a), -0.5 * std::sin(a), 0.5 * std::cos(a), 0.5 * std::sin(a))};
  const std::vector<Segment> fresh = {seg(-0.2, 0, 0.2, 0)};
  EXPECT_TRUE(diffWalls(tilted, fresh, dp).empty());
  DiffParams strict = dp;
  strict.max_angle = 5.0 * M_PI / 180.0;
  EXPECT_EQ(diffWalls(tilted, fresh, strict).size(), 1u);
}

TEST(WallDiff, ShortLeftoversAreDroppedOnlyWhenSplit) {
  DiffParams dp;
  const std::vector<Segment> known = {seg(0, 0, 9.95, 0)};
  EXPECT_TRUE(diffWalls(known, std::vector<Segment>{seg(0, 0, 10, 0)}, dp).empty());
  dp.min_length = 0.01;
  auto kept = diffWalls(known, std::vector<Segment>{seg(0, 0, 10, 0)}, dp);
  ASSERT_EQ(kept.size(), 1u);
  expectSeg(kept[0], seg(9.85, 0, 10, 0));
  // A short wall that touches nothing is new, however short.
  EXPECT_EQ(diffWalls(known, std::vector<Segment>{seg(3, 2, 3.02, 2)}, DiffParams{}).size(), 1u);
}

TEST(WallDiff, PointsAreCoveredByNearbyWalls) {
  const std::vector<Segment> known = {seg(0, 0, 1, 0)};
  const DiffParams dp;
  EXPECT_TRUE(diffWalls(known, std::vector<Segment>{seg(0.5, 0.08, 0.5, 0.08)}, dp).empty());
  EXPECT_EQ(diffWalls(known, std::vector<Segment>{seg(0.5, 0.2, 0.5, 0.2)}, dp).size(), 1u);
  // A known point covers no wall, but the same point again.
  const std::vector<Segment> point = {seg(0.5, 0, 0.5, 0)};
  EXPECT_EQ(diffWalls(point, std::vector<Segment>{seg(0, 0, 1, 0)}, dp).size(), 1u);
  EXPECT_TRUE(diffWalls(point, std::vector<Segment>{seg(0.55, 0.05, 0.55, 0.05)}, dp).empty());
}

TEST(WallDiff, NonFiniteInputIsSkipped) {
  const DiffParams dp;
  const std::vector<Segment> known = {seg(NAN, 0, 1, 0), seg(0, 0, 10, 0)};
  const std::vector<Segment> fresh = {seg(0, INFINITY, 1, 0), seg(1, 0.01, 2, 0.01),
                                      seg(0, 5, 1, 5)};
  auto out = diffWalls(known, fresh, dp);
  ASSERT_EQ(out.size(), 1u);
  expectSeg(out[0], seg(0, 5, 1, 5));
}

TEST(WallDiff, ValidateNamesTheField) {
  DiffParams dp;
  dp.tolerance = -1;
  EXPECT_EQ(dp.validate().error().message,
            "diff parameter tolerance: expected a finite value >= 0");
  dp = {};
  dp.overlap = NAN;
  EXPECT_EQ(dp.validate().error().message, "diff parameter overlap: expected a finite value >= 0");
  dp = {};
  dp.max_angle = 2.0;
  EXPECT_EQ(dp.validate().error().message, "diff parameter max_angle: expected at most pi/2 rad");
  EXPECT_TRUE(DiffParams{}.validate().ok());
}

TEST(WallDiff, CoveredIntervalsAreMerged) {
  const DiffParams dp;
  auto iv = coveredIntervals(seg(0, 0, 10, 0),
                             std::vector<Segment>{seg(6, 0, 8, 0), seg(1, 0.05, 3, 0.05),
                                                  seg(2.5, 0, 4, 0), seg(5, 1, 9, 1)},
                             dp);
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0].first, 0.1, 1e-12);
  EXPECT_NEAR(iv[0].second, 0.4, 1e-12);
  EXPECT_NEAR(iv[1].first, 0.6, 1e-12);
  EXPECT_NEAR(iv[1].second, 0.8, 1e-12);
}

std::vector<Segment> randomWalls(core::Rng& rng, int n, double size) {
  std::vector<Segment> out;
  for (int i = 0; i < n; ++i) {
    const Vec2 a(rng.uniform(0, size), rng.uniform(0, size));
    // Mostly axis-aligned, like buildings, some arbitrary.
    const double quarter = rng.below(2) == 0 ? 0.0 : M_PI / 2;
    const double ang =
        rng.below(3) == 0 ? rng.uniform(0, M_PI) : quarter + rng.uniform(-0.05, 0.05);
    const double len = rng.uniform(0.0, 3.0);
    out.push_back({a, a + len * Vec2(std::cos(ang), std::sin(ang))});
  }
  return out;
}

// Every point of a new wall is covered or on an output piece; interior points of
// output pieces are uncovered (overlap 0, min_length 0 make this exact).
TEST(WallDiff, PropertyEveryPointIsCoveredOrNew) {
  core::Rng rng(7);
  DiffParams dp{0.15, 0.35, 0.0, 0.0};
  for (int round = 0; round < 20; ++round) {
    const auto known = randomWalls(rng, 60, 8.0);
    auto fresh = randomWalls(rng, 40, 8.0);
    // Some fresh walls are noisy copies of known ones.
    for (int i = 0; i < 20; ++i) {
      const Segment& k = known[rng.below(known.size())];
      const Vec2 jitter(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      fresh.push_back({k.a + jitter + 0.5 * (k.a - k.b), k.b + jitter});
    }
    const auto out = diffWalls(known, fresh, dp);
    auto covered = [&](const Vec2& p, const Segment& s) {
      return std::any_of(known.begin(), known.end(),
                         [&](const Segment& k) { return coveredBy(p, s, k, dp); });
    };
    auto onOutput = [&](const Vec2& p) {
      return std::any_of(out.begin(), out.end(),
                         [&](const Segment& o) { return core::pointSegmentDistance(p, o) < 1e-7; });
    };
    for (const Segment& s : fresh) {
      if (s.length() < 1e-9) continue;
      for (int k = 0; k <= 50; ++k) {
        const Vec2 p = s.at(k / 50.0);
        EXPECT_TRUE(covered(p, s) || onOutput(p)) << "round " << round;
      }
    }
    for (const Segment& o : out) {
      // The fresh segment it came from: the one containing it.
      const auto src = std::find_if(fresh.begin(), fresh.end(), [&](const Segment& s) {
        return core::pointSegmentDistance(o.a, s) < 1e-9 &&
               core::pointSegmentDistance(o.b, s) < 1e-9;
      });
      ASSERT_NE(src, fresh.end());
      for (int k = 1; k < 10; ++k) EXPECT_FALSE(covered(o.at(k / 10.0), *src)) << "round " << round;
    }
  }
}

TEST(WallDiff, WallMapAndSpanAgreeAndKnownOrderDoesNotMatter) {
  core::Rng rng(11);
  auto known = randomWalls(rng, 200, 20.0);
  const auto fresh = randomWalls(rng, 200, 20.0);
  core::WallMap map(core::Box{Vec2(-5, -5), Vec2(30, 30)}, 1.0);
  for (const Segment& k : known) ASSERT_TRUE(map.addWall(k).ok());
  const DiffParams dp;
  const auto a = diffWalls(known, fresh, dp);
  const auto b = diffWalls(map, fresh, dp);
  std::reverse(known.begin(), known.end());
  const auto c = diffWalls(known, fresh, dp);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    expectSeg(b[i], a[i], 1e-12);
    expectSeg(c[i], a[i], 1e-12);
  }
  EXPECT_LT(a.size(), fresh.size() + 40);  // sanity: a diff, not an explosion
}

TEST(WallDiff, DedupeKeepsTheLongestAndInputOrder) {
  const std::vector<Segment> walls = {seg(0, 0, 4, 0), seg(4, 0.05, 0, 0.05),   // reversed copy
                                      seg(0, 3, 0, 5), seg(-1, 0.02, 6, 0.02),  // the longest
                                      seg(0, 3, 0, 5)};
  const auto out = dedupeWalls(walls, DiffParams{});
  ASSERT_EQ(out.size(), 2u);
  expectSeg(out[0], seg(0, 3, 0, 5));  // input index 2 comes before index 3
  expectSeg(out[1], seg(-1, 0.02, 6, 0.02));
  EXPECT_TRUE(dedupeWalls(std::vector<Segment>{}, DiffParams{}).empty());
}

}  // namespace
}  // namespace pecman::mapping
