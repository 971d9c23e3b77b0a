#include "central/mapping/wall_ingest.hpp"

#include <gtest/gtest.h>

#include "central/mapping/testing/synthetic_grid.hpp"

namespace pecman::mapping {
namespace {

using core::Segment;
using core::Vec2;
using testing::fillRect;
using testing::makeGrid;

double totalLength(const std::vector<Segment>& s) {
  double l = 0.0;
  for (const Segment& w : s) l += w.length();
  return l;
}

// The SLAM map of an 8 x 4 m room at 0.05 m: `explored` cells from the left are
// known (free inside, walls 2 cells thick); `pad` unknown cells are added on
// the left and bottom with the origin moved accordingly (how a SLAM grid grows).
core::OccupancyGrid slam(int explored, int pad = 0) {
  auto g = makeGrid(200 + pad, 120 + pad, 0.05, -1, core::Pose2{-0.05 * pad, -0.05 * pad, 0.0});
  const int x0 = 20 + pad, y0 = 20 + pad;
  fillRect(g, x0, y0, x0 + 160, y0 + 80, 100);
  fillRect(g, x0 + 2, y0 + 2, x0 + 158, y0 + 78, 0);
  fillRect(g, x0 + explored, y0 - 1, x0 + 161, y0 + 81, -1);  // not seen yet
  fillRect(g, x0 + 30, y0 + 40, x0 + 31, y0 + 41, 100);       // a point obstacle
  return g;
}

TEST(WallIngest, GrowingMapYieldsOnlyTheNewWalls) {
  WallIngest ingest(IngestParams{});
  auto first = ingest.ingest(slam(80));
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_GT(first->size(), 0u);
  // About 2 x 4 m of the long walls and the left wall (faces deduped).
  EXPECT_GT(totalLength(*first), 0.8 * (2 * 4.0 + 3.9));
  EXPECT_LT(totalLength(*first), 1.3 * (2 * 4.0 + 3.9) + 1.0);

  auto second = ingest.ingest(slam(160));
  ASSERT_TRUE(second.ok());
  // The other half: 2 x 4 m more long wall plus the right wall, with overlaps.
  EXPECT_GT(totalLength(*second), 0.8 * (2 * 4.0 + 3.9));
  EXPECT_LT(totalLength(*second), 1.3 * (2 * 4.0 + 3.9) + 1.0);
  for (const Segment& s : *second) {
    EXPECT_GT(std::max(s.a.x(), s.b.x()), 4.5) << "an old wall came back: " << s.a.transpose();
  }
  // Everything seen is now known: a repeat, or the same map grown by padding, adds nothing.
  auto again = ingest.ingest(slam(160));
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->empty()) << again->size();
  auto padded = ingest.ingest(slam(160, 37));
  ASSERT_TRUE(padded.ok());
  EXPECT_TRUE(padded->empty()) << padded->size();
  EXPECT_EQ(ingest.known().size(), first->size() + second->size());
}

TEST(WallIngest, TransformPlacesWallsInThePlanningFrame) {
  IngestParams p;
  p.extract.transform = core::Pose2{100.0, -50.0, M_PI / 2};
  WallIngest ingest(p);
  auto walls = ingest.ingest(slam(160));
  ASSERT_TRUE(walls.ok());
  for (const Segment& s : *walls) {
    // Grid x in [1, 9] m, y in [1, 5] m -> planning x = 100 - y, y = -50 + x.
    EXPECT_GE(s.a.x(), 100 - 5.1);
    EXPECT_LE(s.a.x(), 100 - 0.9);
    EXPECT_GE(s.a.y(), -50 + 0.9);
    EXPECT_LE(s.a.y(), -50 + 9.1);
  }
}

TEST(WallIngest, PriorWallsAreNotReturned) {
  WallIngest a(IngestParams{});
  auto all = a.ingest(slam(160));
  ASSERT_TRUE(all.ok());
  WallIngest b(IngestParams{});
  b.addKnown(*all);
  auto none = b.ingest(slam(160));
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->empty());
}

TEST(WallIngest, ErrorsLeaveTheStateAlone) {
  WallIngest ingest(IngestParams{});
  auto bad = slam(160);
  bad.data.resize(10);
  EXPECT_FALSE(ingest.ingest(bad).ok());
  EXPECT_TRUE(ingest.known().empty());
  IngestParams p;
  p.diff.tolerance = 0.1;
  p.diff.max_angle = 3.0;
  WallIngest wrong(p);
  auto r = wrong.ingest(slam(160));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "diff parameter max_angle: expected at most pi/2 rad");
  EXPECT_TRUE(wrong.known().empty());
}

TEST(WallIngest, Deterministic) {
  WallIngest a(IngestParams{}), b(IngestParams{});
  for (int explored : {60, 110, 160}) {
    auto x = a.ingest(slam(explored));
    auto y = b.ingest(slam(explored));
    ASSERT_TRUE(x.ok() && y.ok());
    ASSERT_EQ(x->size(), y->size());
    for (std::size_t i = 0; i < x->size(); ++i) {
      EXPECT_EQ((*x)[i].a, (*y)[i].a);
      EXPECT_EQ((*x)[i].b, (*y)[i].b);
    }
  }
}

}  // namespace
}  // namespace pecman::mapping
