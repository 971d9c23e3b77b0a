// FleetIngest: grids in robot frames -> walls in the planning frame -> deltas.
#include <gtest/gtest.h>

#include <cmath>

#include "central/fleet/fleet_ingest.hpp"
#include "tests/unit/fleet/delta_log_testing.hpp"
#include "central/mapping/testing/synthetic_grid.hpp"

namespace pecman::fleet {
namespace {

namespace mt = mapping::testing;

FleetConfig twoRobots(MapMode mode) {
  FleetConfig c;
  c.source = "test";
  c.mode = mode;
  c.bounds = core::Box{core::Vec2(-20, -20), core::Vec2(20, 20)};
  c.robots.resize(2);
  c.robots[0].name = "robot1";
  c.robots[0].transform = core::Pose2{2.0, 3.0, 0.0};
  c.robots[1].name = "robot2";
  // robot2's SLAM frame coincides with robot1's: the same grid shows the
  // same wall at the same place in "map".
  c.robots[1].transform = core::Pose2{2.0, 3.0, 0.0};
  return c;
}

/// A 10 m x 10 m grid (0.1 m cells) with a wall along y = 5 m from x = 1 to 9 m.
core::OccupancyGrid wallGrid() {
  core::OccupancyGrid g = mt::makeGrid(100, 100, 0.1, 0);
  mt::drawLine(g, 10, 50, 90, 50, 1);
  return g;
}

double maxDistanceToLine(const std::vector<core::Segment>& walls, const core::Segment& line) {
  double d = 0.0;
  for (const auto& s : walls) {
    d = std::max({d, core::pointSegmentDistance(s.a, line), core::pointSegmentDistance(s.b, line)});
  }
  return d;
}

TEST(FleetIngest, WallsArriveInThePlanningFrame) {
  const FleetConfig c = twoRobots(MapMode::kShared);
  DeltaLog log;
  FleetIngest ingest(c, log);
  auto rep = ingest.ingest(0, wallGrid());
  ASSERT_TRUE(rep.ok()) << rep.error().message;
  ASSERT_EQ(log.size(), 1u);
  auto cur = log.cursor();
  const auto entries = testing::readEntries(cur);
  ASSERT_EQ(entries.size(), 1u);
  const WallDelta* d = &entries[0];
  EXPECT_EQ(d->source, 0);
  ASSERT_FALSE(d->walls.empty());
  // Cell centres: y = 5.05 m in the grid frame -> 8.05 m in "map"; x 1.05..9.05 -> 3.05..11.05.
  const core::Segment expected{core::Vec2(3.05, 8.05), core::Vec2(11.05, 8.05)};
  EXPECT_LT(maxDistanceToLine(d->walls, expected), 0.2);
}

TEST(FleetIngest, RotatedRobotFrameIsRotatedIntoTheSharedFrame) {
  FleetConfig c = twoRobots(MapMode::kShared);
  c.robots[0].transform = core::Pose2{0.0, 0.0, M_PI / 2};
  DeltaLog log;
  FleetIngest ingest(c, log);
  ASSERT_TRUE(ingest.ingest(0, wallGrid()).ok());
  auto cur = log.cursor();
  const auto entries = testing::readEntries(cur);
  ASSERT_EQ(entries.size(), 1u);
  const WallDelta* d = &entries[0];
  // (x, 5.05) -> (-5.05, x): a vertical wall at x = -5.05.
  EXPECT_LT(maxDistanceToLine(d->walls, core::Segment{core::Vec2(-5.05, 1.05), core::Vec2(-5.05, 9.05)}), 0.2);
}

TEST(FleetIngest, RepeatedGridGivesNoDeltaAndGrowthOnlyTheNewPart) {
  const FleetConfig c = twoRobots(MapMode::kShared);
  DeltaLog log;
  FleetIngest ingest(c, log);
  ASSERT_TRUE(ingest.ingest(0, wallGrid()).ok());
  auto again = ingest.ingest(0, wallGrid());
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->appended, 0u);
  EXPECT_EQ(log.size(), 1u);
  core::OccupancyGrid grown = wallGrid();
  mt::drawLine(grown, 20, 10, 20, 40, 1);  // a new wall along x = 2.05 m, y 1.05..4.05
  auto rep = ingest.ingest(0, grown);
  ASSERT_TRUE(rep.ok());
  ASSERT_EQ(log.size(), 2u);
  auto cur = log.cursor();
  const auto entries = testing::readEntries(cur);
  ASSERT_EQ(entries.size(), 2u);
  const WallDelta* d = &entries[1];
  EXPECT_LT(maxDistanceToLine(d->walls, core::Segment{core::Vec2(4.05, 4.05), core::Vec2(4.05, 7.05)}), 0.2);
}

TEST(FleetIngest, SharedModeSendsAWallTwoRobotsSeeOnce) {
  const FleetConfig c = twoRobots(MapMode::kShared);
  DeltaLog log;
  FleetIngest ingest(c, log);
  ASSERT_TRUE(ingest.ingest(0, wallGrid()).ok());
  auto second = ingest.ingest(1, wallGrid());
  ASSERT_TRUE(second.ok());
  EXPECT_GT(second->extracted_new, 0u);  // new for robot2's own map...
  EXPECT_EQ(second->appended, 0u);       // ...but the fleet knew it already
  EXPECT_EQ(log.size(), 1u);
}

TEST(FleetIngest, IndependentModeKeepsEachRobotsWallsApart) {
  const FleetConfig c = twoRobots(MapMode::kIndependent);
  DeltaLog log;
  FleetIngest ingest(c, log);
  ASSERT_TRUE(ingest.ingest(0, wallGrid()).ok());
  ASSERT_TRUE(ingest.ingest(1, wallGrid()).ok());
  ASSERT_EQ(log.size(), 2u);
  auto cur = log.cursor();
  const auto entries = testing::readEntries(cur);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].source, 0);
  EXPECT_EQ(entries[1].source, 1);
  // Robot 2's planner needs the wall, but the fleet knew it already: the
  // fleet map (and the coordinator's) hold it once, not once per robot.
  EXPECT_EQ(entries[0].fleet_new, entries[0].walls.size());
  EXPECT_EQ(entries[1].fleet_new, 0u);
  EXPECT_EQ(ingest.fleetWalls().size(), entries[0].walls.size());
  auto coord = log.cursor(DeltaLog::kFleet);
  std::size_t fleet_walls = 0;
  (void)coord.read([](auto) {}, [&](const WallDelta& d) { fleet_walls += coord.wallsOf(d).size(); });
  EXPECT_EQ(fleet_walls, entries[0].walls.size());
  auto robot2 = log.cursor(1);
  const auto own = testing::readEntries(robot2);
  ASSERT_EQ(own.size(), 1u);
  EXPECT_EQ(robot2.wallsOf(own[0]).size(), entries[1].walls.size());
}

TEST(FleetIngest, WallsOutsideThePlanningBoundsAreClipped) {
  FleetConfig c = twoRobots(MapMode::kShared);
  c.bounds = core::Box{core::Vec2(-20, -20), core::Vec2(7, 20)};  // cuts the wall at x = 7
  DeltaLog log;
  FleetIngest ingest(c, log);
  ASSERT_TRUE(ingest.ingest(0, wallGrid()).ok());
  auto cur = log.cursor();
  const auto entries = testing::readEntries(cur);
  ASSERT_EQ(entries.size(), 1u);
  const WallDelta* d = &entries[0];
  for (const auto& s : d->walls) {
    EXPECT_LE(s.a.x(), 7.0 + 1e-9);
    EXPECT_LE(s.b.x(), 7.0 + 1e-9);
  }
}

TEST(FleetIngest, BadGridIsAnErrorNamingTheRobotAndNothingIsAppended) {
  const FleetConfig c = twoRobots(MapMode::kShared);
  DeltaLog log;
  FleetIngest ingest(c, log);
  core::OccupancyGrid g = wallGrid();
  g.data.resize(10);  // inconsistent with width * height
  auto r = ingest.ingest(1, g);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("robot2/map"), std::string::npos) << r.error().message;
  EXPECT_EQ(log.size(), 0u);
  EXPECT_FALSE(ingest.ingest(5, wallGrid()).ok());
  // Still works afterwards.
  ASSERT_TRUE(ingest.ingest(1, wallGrid()).ok());
  EXPECT_EQ(log.size(), 1u);
}

TEST(FleetIngest, UnknownSpaceIsNotAWall) {
  const FleetConfig c = twoRobots(MapMode::kShared);
  DeltaLog log;
  FleetIngest ingest(c, log);
  core::OccupancyGrid g = mt::makeGrid(100, 100, 0.1, -1);  // all unknown (nothing explored)
  mt::fillRect(g, 40, 40, 60, 60, 0);                       // a free patch
  auto r = ingest.ingest(0, g);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->appended, 0u);
  EXPECT_EQ(log.size(), 0u);
}

}  // namespace
}  // namespace pecman::fleet
