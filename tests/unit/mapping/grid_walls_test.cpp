#include "central/mapping/grid_walls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "central/mapping/testing/synthetic_grid.hpp"
#include "shared/core/rng.hpp"

namespace pecman::mapping {
namespace {

using core::Segment;
using core::Vec2;
using testing::drawRoom;
using testing::fillRect;
using testing::makeGrid;

// True if some wall matches s (either direction) with endpoints within tol.
bool hasWall(const std::vector<Segment>& walls, const Segment& s, double tol) {
  for (const Segment& w : walls) {
    if ((core::dist(w.a, s.a) <= tol && core::dist(w.b, s.b) <= tol) ||
        (core::dist(w.a, s.b) <= tol && core::dist(w.b, s.a) <= tol)) {
      return true;
    }
  }
  return false;
}

std::string dump(const std::vector<Segment>& walls) {
  std::ostringstream os;
  for (const Segment& w : walls) {
    os << "(" << w.a.x() << "," << w.a.y() << ")-(" << w.b.x() << "," << w.b.y() << ")\n";
  }
  return os.str();
}

// A 60 x 40 grid at 0.1 m, free inside a room whose outer box is cells
// [10, 50) x [5, 35), walls `t` cells thick.
core::OccupancyGrid room(int t, const core::Pose2& origin = {}) {
  auto g = makeGrid(60, 40, 0.1, -1, origin);
  fillRect(g, 10, 5, 50, 35, 0);
  drawRoom(g, 10, 5, 50, 35, t);
  return g;
}

// The four centre lines of the room's walls (map frame, identity origin).
std::vector<Segment> roomCentreLines(int t) {
  const double c = 0.1 * (t / 2.0);  // wall centre inset from the outer box
  const double x0 = 1.0 + c, x1 = 5.0 - c, y0 = 0.5 + c, y1 = 3.5 - c;
  return {{Vec2(x0, y0), Vec2(x1, y0)},
          {Vec2(x1, y0), Vec2(x1, y1)},
          {Vec2(x1, y1), Vec2(x0, y1)},
          {Vec2(x0, y1), Vec2(x0, y0)}};
}

TEST(GridWalls, ThinRoomGivesFourWallsOnTheCellCentres) {
  for (int t : {1, 2}) {
    auto r = extractWalls(room(t), {});
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->segments.size(), 4u) << "thickness " << t << "\n" << dump(r->segments);
    // Tolerance (1.5 cells) plus half the wall thickness.
    for (const Segment& e : roomCentreLines(t)) {
      EXPECT_TRUE(hasWall(r->segments, e, 0.15 + 0.05 * t)) << "thickness " << t << "\n"
                                                            << dump(r->segments);
    }
  }
}

TEST(GridWalls, ThickRoomKeepsBothFacesUnlessTheToleranceCoversThem) {
  auto faces = extractWalls(room(3), {});
  ASSERT_TRUE(faces.ok());
  EXPECT_EQ(faces->segments.size(), 8u) << dump(faces->segments);
  ExtractParams coarse;
  coarse.tolerance = 0.25;
  auto merged = extractWalls(room(3), coarse);
  ASSERT_TRUE(merged.ok());
  ASSERT_EQ(merged->segments.size(), 4u) << dump(merged->segments);
  for (const Segment& e : roomCentreLines(3)) {
    EXPECT_TRUE(hasWall(merged->segments, e, 0.25 + 0.15)) << dump(merged->segments);
  }
}

TEST(GridWalls, BoundsCoverTheGrid) {
  auto r = extractWalls(room(1), {});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->bounds.min.x(), 0.0, 1e-12);
  EXPECT_NEAR(r->bounds.min.y(), 0.0, 1e-12);
  EXPECT_NEAR(r->bounds.max.x(), 6.0, 1e-12);
  EXPECT_NEAR(r->bounds.max.y(), 4.0, 1e-12);
  auto map = toWallMap(*r);
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->size(), 4u);
  EXPECT_FALSE(map->pointClear(Vec2(1.05, 2.0), 0.01));  // on the left wall
  EXPECT_TRUE(map->pointClear(Vec2(3.0, 2.0), 1.0));     // room centre
}

TEST(GridWalls, DoorSplitsTheWallAndStaysOpen) {
  auto g = room(1);
  fillRect(g, 25, 5, 35, 6, 0);  // 1 m door in the bottom wall, x in [2.5, 3.5)
  auto r = extractWalls(g, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->segments.size(), 5u) << dump(r->segments);
  auto map = toWallMap(*r);
  ASSERT_TRUE(map.ok());
  // Walking straight through the door keeps > 0.3 m from every wall.
  EXPECT_TRUE(map->segmentClear(Vec2(3.0, 0.0), Vec2(3.0, 1.5), 0.3));
  EXPECT_FALSE(map->segmentClear(Vec2(2.0, 0.0), Vec2(2.0, 1.5), 0.0));
}

// Every wall of `b` is the wall of `a` moved by `pose`, in the same order.
void expectMoved(const std::vector<Segment>& a, const std::vector<Segment>& b,
                 const core::Pose2& pose) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(core::dist(pose.apply(a[i].a), b[i].a), 1e-9) << i;
    EXPECT_LT(core::dist(pose.apply(a[i].b), b[i].b), 1e-9) << i;
  }
}

TEST(GridWalls, OriginYawRotatesAboutTheCornerOfCellZero) {
  auto plain = extractWalls(room(1), {});
  const core::Pose2 origin{2.0, -1.0, 0.3};
  auto turned = extractWalls(room(1, origin), {});
  ASSERT_TRUE(plain.ok() && turned.ok());
  expectMoved(plain->segments, turned->segments, origin);
  // Cell (10, 5)'s centre (the room's corner) goes to origin + R(0.3) (1.05, 0.55).
  const Vec2 corner = origin.apply(Vec2(1.05, 0.55));
  bool found = false;
  for (const Segment& s : turned->segments) {
    found = found || core::dist(s.a, corner) < 0.16 || core::dist(s.b, corner) < 0.16;
  }
  EXPECT_TRUE(found) << dump(turned->segments);
  // Bounds: the rotated 6 x 4 rectangle's box.
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(turned->bounds.min.x(), 2.0 - 4.0 * s, 1e-9);
  EXPECT_NEAR(turned->bounds.max.x(), 2.0 + 6.0 * c, 1e-9);
  EXPECT_NEAR(turned->bounds.min.y(), -1.0, 1e-9);
  EXPECT_NEAR(turned->bounds.max.y(), -1.0 + 6.0 * s + 4.0 * c, 1e-9);
  for (const Segment& w : turned->segments) {
    EXPECT_TRUE(turned->bounds.contains(w.a) && turned->bounds.contains(w.b));
  }
}

TEST(GridWalls, TransformComposesAfterTheOrigin) {
  const core::Pose2 origin{-3.0, 1.0, 3.14};  // stata_basement-style yaw
  const core::Pose2 transform{10.0, 5.0, -0.7};
  auto local = extractWalls(room(2, origin), {});
  ExtractParams p;
  p.transform = transform;
  auto shared = extractWalls(room(2, origin), p);
  ASSERT_TRUE(local.ok() && shared.ok());
  expectMoved(local->segments, shared->segments, transform);
  auto map = toWallMap(*shared);
  ASSERT_TRUE(map.ok()) << map.error().message;
  // The room centre (3, 2) in grid coordinates is free in the shared frame.
  const Vec2 centre = transform.compose(origin).apply(Vec2(3.0, 2.0));
  EXPECT_TRUE(map->pointClear(centre, 1.2));
  EXPECT_FALSE(map->pointClear(centre, 1.6));  // the long walls are 1.45 m away
}

TEST(GridWalls, UnknownBorderingFreeSpaceIsAWallOnlyWhenAsked) {
  auto g = makeGrid(40, 30, 0.1, -1);
  fillRect(g, 10, 10, 30, 20, 0);  // free island in unknown, no occupied cell
  auto plain = extractWalls(g, {});
  ASSERT_TRUE(plain.ok());
  EXPECT_TRUE(plain->segments.empty());
  ExtractParams p;
  p.unknown_is_wall = true;
  auto walls = extractWalls(g, p);
  ASSERT_TRUE(walls.ok());
  ASSERT_EQ(walls->segments.size(), 4u) << dump(walls->segments);
  // The unknown ring around [10, 30) x [10, 20): cell centres 0.95 .. 3.05, 0.95 .. 2.05.
  EXPECT_TRUE(hasWall(walls->segments, {Vec2(0.95, 1.05), Vec2(0.95, 1.95)}, 0.16))
      << dump(walls->segments);
  EXPECT_TRUE(hasWall(walls->segments, {Vec2(1.05, 2.05), Vec2(2.95, 2.05)}, 0.16))
      << dump(walls->segments);
  const auto cells = wallCells(g, p);
  EXPECT_EQ(cells[9 * 40 + 9], 0);    // diagonal corner: no free 4-neighbour
  EXPECT_EQ(cells[9 * 40 + 10], 1);   // below the island
  EXPECT_EQ(cells[15 * 40 + 15], 0);  // free inside
}

TEST(GridWalls, FreeSpaceAtTheGridEdgeIsClosedByUnknownIsWall) {
  auto g = makeGrid(20, 20, 0.5, -1);
  fillRect(g, 0, 5, 15, 15, 0);  // free band running out of the left edge
  ExtractParams p;
  p.unknown_is_wall = true;
  auto r = extractWalls(g, p);
  ASSERT_TRUE(r.ok());
  auto map = toWallMap(*r);
  ASSERT_TRUE(map.ok());
  // Leaving through the left edge now hits a wall at x = 0.25 (edge cell centres).
  EXPECT_FALSE(map->segmentClear(Vec2(4.0, 5.0), Vec2(0.0, 5.0), 0.0));
  EXPECT_TRUE(map->segmentClear(Vec2(4.0, 5.0), Vec2(0.5, 5.0), 0.2));
  p.unknown_is_wall = false;
  auto open = extractWalls(g, p);
  ASSERT_TRUE(open.ok());
  EXPECT_TRUE(open->segments.empty());
}

TEST(GridWalls, OccupancyThresholdsApply) {
  auto g = makeGrid(30, 30, 0.1, 0);
  fillRect(g, 5, 10, 25, 11, 50);  // a "maybe" wall at 50 %
  auto def = extractWalls(g, {});
  ASSERT_TRUE(def.ok());
  EXPECT_TRUE(def->segments.empty());
  ExtractParams p;
  p.occupied_above = 49.0;
  auto low = extractWalls(g, p);
  ASSERT_TRUE(low.ok());
  ASSERT_EQ(low->segments.size(), 1u);
  EXPECT_NEAR(low->segments[0].length(), 1.9, 1e-9);  // centres 0.55 .. 2.45
}

TEST(GridWalls, SpecklesAreOneCellWideUnlessFiltered) {
  auto g = makeGrid(30, 30, 0.1, 0);
  fillRect(g, 7, 8, 8, 9, 100);     // one cell
  fillRect(g, 15, 5, 16, 25, 100);  // a 2 m wall
  auto all = extractWalls(g, {});
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all->segments.size(), 2u) << dump(all->segments);
  // The speckle is a segment across its cell (0.1 m), centred on the cell:
  // a zero-length wall would stop a robot but no ray could ever see it.
  bool speckle = false;
  for (const Segment& s : all->segments) {
    if (std::abs(s.length() - 0.1) < 1e-9) {
      speckle = true;
      EXPECT_NEAR(0.5 * (s.a.x() + s.b.x()), 0.75, 1e-9);
      EXPECT_NEAR(0.5 * (s.a.y() + s.b.y()), 0.85, 1e-9);
    }
  }
  EXPECT_TRUE(speckle) << dump(all->segments);
  ExtractParams p;
  p.min_segment_length = 0.5;
  auto filtered = extractWalls(g, p);
  ASSERT_TRUE(filtered.ok());
  ASSERT_EQ(filtered->segments.size(), 1u);
  EXPECT_NEAR(filtered->segments[0].length(), 1.9, 1e-9);
}

TEST(GridWalls, ClosingJoinsDashedWalls) {
  auto g = makeGrid(40, 20, 0.1, 0);
  for (int x = 5; x < 35; x += 3) fillRect(g, x, 10, x + 2, 11, 100);  // 2 on, 1 off
  auto dashed = extractWalls(g, {});
  ASSERT_TRUE(dashed.ok());
  EXPECT_EQ(dashed->segments.size(), 10u);
  ExtractParams p;
  p.closing_cells = 1;
  auto closed = extractWalls(g, p);
  ASSERT_TRUE(closed.ok());
  ASSERT_EQ(closed->segments.size(), 1u) << dump(closed->segments);
  EXPECT_NEAR(closed->segments[0].length(), 2.8, 1e-9);  // centres 0.55 .. 3.35
}

TEST(GridWalls, ThinningGivesTheCentreLineOfThickWalls) {
  auto g = makeGrid(60, 30, 0.1, 0);
  fillRect(g, 5, 10, 55, 17, 100);  // 7 cells thick, centre row 13 (y = 1.35)
  auto thick = extractWalls(g, {});
  ASSERT_TRUE(thick.ok());
  EXPECT_EQ(thick->segments.size(), 4u);  // the outline
  ExtractParams p;
  p.thin = true;
  auto thin = extractWalls(g, p);
  ASSERT_TRUE(thin.ok());
  ASSERT_GE(thin->segments.size(), 1u);
  double length = 0.0;
  for (const Segment& s : thin->segments) {
    length += s.length();
    EXPECT_NEAR(s.a.y(), 1.35, 0.16);
    EXPECT_NEAR(s.b.y(), 1.35, 0.16);
  }
  EXPECT_GT(length, 4.0);
  EXPECT_LT(length, 5.2);
}

TEST(GridWalls, BadInputIsAnErrorNotACrash) {
  auto g = room(1);
  auto bad = g;
  bad.data.pop_back();
  EXPECT_EQ(extractWalls(bad, {}).error().message,
            "occupancy grid: expected width * height = 2400 values, got 2399");
  bad = g;
  bad.width = 0;
  EXPECT_EQ(extractWalls(bad, {}).error().message, "occupancy grid: expected width and height > 0");
  bad = g;
  bad.resolution = 0.0;
  EXPECT_EQ(extractWalls(bad, {}).error().message,
            "occupancy grid: expected a finite resolution > 0 m/cell");
  bad = g;
  bad.origin.yaw = std::nan("");
  EXPECT_EQ(extractWalls(bad, {}).error().message, "occupancy grid: expected a finite origin pose");
  ExtractParams p;
  p.transform.x = INFINITY;
  EXPECT_EQ(extractWalls(g, p).error().message,
            "wall extraction: transform: expected a finite x, y, yaw");
  p = {};
  p.min_segment_length = -1.0;
  EXPECT_EQ(extractWalls(g, p).error().message,
            "wall extraction: min_segment_length: expected a finite value >= 0 m");
  p = {};
  p.closing_cells = 99;
  EXPECT_EQ(extractWalls(g, p).error().message, "wall extraction: closing_cells: expected 0..50");
  p = {};
  p.occupied_above = 150.0;
  EXPECT_FALSE(extractWalls(g, p).ok());
  EXPECT_TRUE(wallCells(bad, {}).size() == g.data.size());  // bad origin: mask still fine
  bad = g;
  bad.data.clear();
  EXPECT_TRUE(wallCells(bad, {}).empty());
}

TEST(GridWalls, EmptyAndFullGrids) {
  auto free_grid = makeGrid(50, 50, 0.05, 0);
  auto none = extractWalls(free_grid, {});
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->segments.empty());
  auto full = makeGrid(50, 50, 0.05, 100);
  auto box = extractWalls(full, {});
  ASSERT_TRUE(box.ok());
  EXPECT_EQ(box->segments.size(), 4u) << dump(box->segments);
  auto one = makeGrid(1, 1, 1.0, 100);
  auto dot = extractWalls(one, {});
  ASSERT_TRUE(dot.ok());
  ASSERT_EQ(dot->segments.size(), 1u);
  // A one-cell grid: the speckle spans its cell at the centre line.
  EXPECT_EQ(dot->segments[0].a, Vec2(0.0, 0.5));
  EXPECT_EQ(dot->segments[0].b, Vec2(1.0, 0.5));
}

TEST(GridWalls, RandomGridsGiveWallsInsideTheBounds) {
  core::Rng rng(99);
  for (int round = 0; round < 300; ++round) {
    const auto w = static_cast<std::uint32_t>(1 + rng.below(40));
    const auto h = static_cast<std::uint32_t>(1 + rng.below(40));
    auto g = makeGrid(w, h, rng.uniform(0.01, 2.0), 0,
                      core::Pose2{rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-7, 7)});
    for (auto& v : g.data) v = static_cast<std::int8_t>(static_cast<int>(rng.below(256)) - 128);
    ExtractParams p;
    p.unknown_is_wall = rng.below(2) == 0;
    p.thin = !p.unknown_is_wall && rng.below(4) == 0;
    p.closing_cells = static_cast<int>(rng.below(3));
    p.tolerance = rng.uniform(0.0, 3.0) * g.resolution;
    p.min_segment_length = rng.below(2) == 0 ? 0.0 : rng.uniform(0.0, 5.0) * g.resolution;
    p.transform = core::Pose2{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-4, 4)};
    auto r = extractWalls(g, p);
    ASSERT_TRUE(r.ok()) << r.error().message;
    for (const Segment& s : r->segments) {
      ASSERT_TRUE(r->bounds.contains(s.a, 1e-6) && r->bounds.contains(s.b, 1e-6)) << round;
    }
    ASSERT_TRUE(toWallMap(*r).ok()) << round;
  }
}

}  // namespace
}  // namespace pecman::mapping
