#include <gtest/gtest.h>

#include <algorithm>

#include "test_maps.hpp"

namespace pecman::planner {
namespace {

using testing::buildingMap;
using testing::emptyMap;
using testing::expectPathOk;
using testing::expectTreeOk;

// Reveals the building's walls in a seeded random order, a few at a time, to
// a planner that started with an empty map (an unknown building).
void revealBuilding(Strategy strategy, std::uint64_t seed, bool expect_static_clear) {
  const core::WallMap truth = buildingMap();
  std::vector<core::Segment> walls = truth.walls();
  core::Rng order(seed);
  for (std::size_t i = walls.size(); i > 1; --i) std::swap(walls[i - 1], walls[order.below(i)]);
  core::Rng rng(seed + 100);
  Params p;
  p.iterations = 4000;
  p.strategy = strategy;
  Planner planner(p, emptyMap(32, 32), Vec2(30, 30), rng);
  const Vec2 robot(2, 2);
  planner.onObstacles({}, robot, 0.0);
  for (std::size_t i = 0; i < walls.size(); i += 3) {
    const std::size_t end = std::min(walls.size(), i + 3);
    const std::string where = std::string(toString(strategy)) + " seed " + std::to_string(seed) +
                              " walls " + std::to_string(end);
    const RepairReport rep = planner.onWalls({walls.data() + i, end - i}, robot);
    EXPECT_EQ(rep.new_walls, static_cast<int>(end - i)) << where;
    expectTreeOk(planner, expect_static_clear, where);
    if (planner.currentPath().ok()) expectPathOk(planner, robot, where);
  }
  planner.onObstacles({}, robot, 0.0);
  EXPECT_TRUE(planner.currentPath().ok()) << toString(strategy) << " seed " << seed
                                          << ": the building is solvable";
  expectPathOk(planner, robot, "final");
}

TEST(StaticRepair, EagerAndFullKeepEveryEdgeClear) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    revealBuilding(Strategy::kEager, seed, true);
    revealBuilding(Strategy::kFullRebuild, seed, true);
  }
}

TEST(StaticRepair, LazyStrategiesAlwaysReturnValidPaths) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    revealBuilding(Strategy::kLazyEager, seed, false);
    revealBuilding(Strategy::kSwift, seed, false);
  }
}

// An open 40 x 40 m hall, goal on the right, robot on the left: the path is a
// straight line along y = 20.
struct Hall {
  explicit Hall(Strategy s, double swift_radius = 10.0) : rng(42) {
    Params p;
    p.iterations = 6000;
    p.strategy = s;
    p.swift_radius = swift_radius;
    planner = std::make_unique<Planner>(p, emptyMap(40, 40), Vec2(35, 20), rng);
    planner->onObstacles({}, robot, 0.0);
  }
  RepairReport wall(double x1, double y1, double x2, double y2) {
    const core::Segment s{Vec2(x1, y1), Vec2(x2, y2)};
    return planner->onWalls({&s, 1}, robot);
  }
  core::Rng rng;
  Vec2 robot{5, 20};
  std::unique_ptr<Planner> planner;
};

TEST(StaticRepair, LazyStrategiesSkipWorkWhenThePathIsNotBlocked) {
  for (Strategy s : {Strategy::kLazyEager, Strategy::kSwift}) {
    Hall h(s);
    ASSERT_TRUE(h.planner->currentPath().ok());
    const RepairReport rep = h.wall(18, 36, 26, 36);  // 16 m away from the path
    EXPECT_TRUE(rep.skipped) << toString(s);
    EXPECT_FALSE(rep.path_blocked);
    EXPECT_EQ(rep.edges_checked, 0);
    EXPECT_EQ(h.planner->verifiedEpoch(), 0u) << "the far wall stays unchecked";
    EXPECT_EQ(h.planner->counters().static_skipped, 1);
    expectPathOk(*h.planner, h.robot, toString(s));
  }
  Hall eager(Strategy::kEager);
  const RepairReport rep = eager.wall(18, 36, 26, 36);
  EXPECT_FALSE(rep.skipped);
  EXPECT_GT(rep.edges_checked, 0);
  EXPECT_EQ(eager.planner->verifiedEpoch(), 1u);
}

TEST(StaticRepair, LazyStrategiesRepairABlockedPath) {
  for (Strategy s : {Strategy::kLazyEager, Strategy::kSwift}) {
    Hall h(s);
    // Across the straight path; its ends stay within Swift's 10 m scan radius.
    const RepairReport rep = h.wall(20, 14, 20, 26);
    EXPECT_TRUE(rep.path_blocked) << toString(s);
    EXPECT_FALSE(rep.skipped);
    EXPECT_GT(rep.edges_cut + rep.nodes_removed, 0);
    EXPECT_TRUE(rep.path_found);
    EXPECT_FALSE(rep.rebuild) << toString(s) << ": hot-node repair should suffice";
    EXPECT_GT(rep.reconnections, 0);
    expectPathOk(*h.planner, h.robot, toString(s));
    expectTreeOk(*h.planner, false, toString(s));
  }
}

TEST(StaticRepair, SwiftScansOnlyNearThePathLazyEagerScansAll) {
  Hall le(Strategy::kLazyEager);
  Hall sw(Strategy::kSwift);
  for (Hall* h : {&le, &sw}) {
    h->wall(18, 36, 26, 36);  // far, skipped by both
    h->wall(20, 14, 20, 26);  // blocks the path
  }
  EXPECT_EQ(le.planner->verifiedEpoch(), 2u) << "Lazy Eager checked every edge against both walls";
  EXPECT_EQ(sw.planner->verifiedEpoch(), 0u) << "Swift checked only edges near the path";
  expectTreeOk(*le.planner, true, "lazy-eager: all edges clear after its eager pass");
}

TEST(StaticRepair, SwiftRebuildsWhenTheDetourLeavesItsScanRadius) {
  // A 24 m wall across the path: the way round its ends lies more than 10 m
  // from the old path, where Swift checked nothing, so the repaired path meets
  // a lazily left invalid edge and Swift falls back to a full rebuild. Lazy
  // Eager checked every edge and repairs without one.
  Hall sw(Strategy::kSwift);
  const RepairReport s = sw.wall(20, 8, 20, 32);
  EXPECT_TRUE(s.rebuild);
  EXPECT_EQ(sw.planner->counters().forced_rebuilds, 1);
  expectPathOk(*sw.planner, sw.robot, "swift");
  Hall le(Strategy::kLazyEager);
  const RepairReport l = le.wall(20, 8, 20, 32);
  EXPECT_FALSE(l.rebuild);
  EXPECT_TRUE(l.path_found);
  EXPECT_EQ(le.planner->counters().forced_rebuilds, 0);
  expectPathOk(*le.planner, le.robot, "lazy-eager");
}

TEST(StaticRepair, InvalidEdgesLeftBehindForceAFullRebuild) {
  // With a zero scan radius Swift's local repair checks nothing, so the path
  // stays blocked by a lazily left invalid edge: that must force a rebuild.
  Hall sw(Strategy::kSwift, 0.0);
  const RepairReport rep = sw.wall(20, 14, 20, 26);
  EXPECT_TRUE(rep.rebuild);
  EXPECT_EQ(sw.planner->counters().forced_rebuilds, 1);
  EXPECT_TRUE(rep.path_found);
  expectPathOk(*sw.planner, sw.robot, "after rebuild");
  expectTreeOk(*sw.planner, true, "a rebuilt tree is fully checked");
  Hall le(Strategy::kLazyEager);
  le.wall(20, 14, 20, 26);
  EXPECT_EQ(le.planner->counters().forced_rebuilds, 0);
}

TEST(StaticRepair, PushedIntoAnUncheckedRegionStillGetsAValidPath) {
  // Walls seen far from the path are skipped; then the robot is moved (as a
  // King push would) behind them: the path from there must be verified.
  for (Strategy s : {Strategy::kLazyEager, Strategy::kSwift}) {
    Hall h(s);
    h.wall(10, 30, 30, 30);  // far from the path: skipped
    EXPECT_EQ(h.planner->verifiedEpoch(), 0u);
    const Vec2 pushed(20, 34);
    const MorphReport rep = h.planner->onObstacles({}, pushed, 1.0);
    EXPECT_FALSE(rep.stopped) << toString(s);
    EXPECT_GE(rep.static_repairs, 1) << toString(s) << ": the old chains cross the wall";
    expectPathOk(*h.planner, pushed, toString(s));
  }
}

TEST(StaticRepair, FullStrategyRebuildsForEveryStructure) {
  Hall h(Strategy::kFullRebuild);
  const int before = h.planner->counters().rebuilds;
  EXPECT_TRUE(h.wall(18, 36, 26, 36).rebuild);
  EXPECT_TRUE(h.wall(20, 8, 20, 32).rebuild);
  EXPECT_EQ(h.planner->counters().rebuilds, before + 2);
  expectTreeOk(*h.planner, true, "full");
}

TEST(StaticRepair, UnreachableGoalStopsWithoutRebuildingEveryStep) {
  Hall h(Strategy::kLazyEager);
  // Box the goal (35, 20) in.
  const core::Segment box[4] = {{Vec2(33, 18), Vec2(37, 18)}, {Vec2(37, 18), Vec2(37, 22)},
                                {Vec2(37, 22), Vec2(33, 22)}, {Vec2(33, 22), Vec2(33, 18)}};
  const RepairReport rep = h.planner->onWalls(box, h.robot);
  EXPECT_FALSE(rep.path_found);
  const int rebuilds = h.planner->counters().rebuilds;
  for (int i = 0; i < 5; ++i) {
    const MorphReport m = h.planner->onObstacles({}, h.robot, 1.0);
    EXPECT_TRUE(m.stopped);
  }
  EXPECT_EQ(h.planner->counters().rebuilds, rebuilds) << "no rebuild per step once futile";
}

TEST(StaticRepair, WallsOutsideTheBoundsAreClippedOrIgnored) {
  Hall h(Strategy::kEager);
  const core::Segment walls[3] = {{Vec2(-10, 5), Vec2(50, 5)},        // clipped to the hall
                                  {Vec2(-5, -5), Vec2(-1, -1)},       // entirely outside
                                  {Vec2(NAN, 1), Vec2(2, 2)}};        // not a number
  const RepairReport rep = h.planner->onWalls(walls, h.robot);
  EXPECT_EQ(rep.new_walls, 1);
  EXPECT_EQ(h.planner->map().size(), 1u);
  expectTreeOk(*h.planner, true, "clipped");
}

}  // namespace
}  // namespace pecman::planner
