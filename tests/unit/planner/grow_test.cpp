#include <gtest/gtest.h>

#include "test_maps.hpp"

namespace pecman::planner {
namespace {

using testing::buildingMap;
using testing::expectPathOk;
using testing::expectTreeOk;

TEST(Grow, InvariantsHoldOverManySeeds) {
  const core::WallMap map = buildingMap();
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    core::Rng rng(seed);
    Params p;
    p.iterations = 1500 + static_cast<int>(seed) * 40;
    Planner planner(p, map, Vec2(30, 30), rng);
    expectTreeOk(planner, true, "seed " + std::to_string(seed));
    const auto rep = planner.onObstacles({}, Vec2(2, 2), 0.0);
    if (planner.currentPath().ok()) {
      expectPathOk(planner, Vec2(2, 2), "seed " + std::to_string(seed));
    } else {
      EXPECT_TRUE(rep.stopped);
    }
  }
}

TEST(Grow, DenseTreeFindsNearOptimalPath) {
  core::Rng rng(7);
  Params p;
  p.iterations = 15000;
  Planner planner(p, buildingMap(), Vec2(30, 30), rng);
  planner.onObstacles({}, Vec2(2, 2), 0.0);
  ASSERT_TRUE(planner.currentPath().ok());
  expectPathOk(planner, Vec2(2, 2), "dense");
  // Through the doors: room 0 door at x 2.4..4.0 (y 14), room 4's at x 28..29.6 (y 18).
  // Shortest route with 0.5 m clearance is about 47.6 m; RRT* must come close.
  EXPECT_LT(planner.currentPath().cost, 53.0);
  EXPECT_GT(planner.currentPath().cost, 40.0);
}

TEST(Grow, SameSeedSameTree) {
  auto build = [](std::uint64_t seed) {
    core::Rng rng(seed);
    Params p;
    p.iterations = 2000;
    Planner planner(p, buildingMap(), Vec2(30, 30), rng);
    planner.onObstacles({}, Vec2(2, 2), 0.0);
    return std::make_pair(planner.tree().liveCount(), planner.currentPath().cost);
  };
  EXPECT_EQ(build(5), build(5));
  EXPECT_NE(build(5), build(6));
}

TEST(Grow, GrowToNodesReachesTheCount) {
  core::Rng rng(1);
  Params p;
  p.iterations = 1;
  Planner planner(p, buildingMap(), Vec2(30, 30), rng);
  const auto g = planner.growToNodes(5000, 1'000'000);
  EXPECT_EQ(planner.tree().liveCount(), 5000u);
  EXPECT_GT(g.iterations, 5000);  // some samples fall into inflated walls
  expectTreeOk(planner, true, "growToNodes");
}

TEST(Grow, NearRadiusFollowsTheRrtStarFormula) {
  core::Rng rng(1);
  Params p;
  p.iterations = 100;
  p.step = 100.0;  // so the cap does not bind
  Planner planner(p, testing::emptyMap(32, 32), Vec2(16, 16), rng);
  const double n = static_cast<double>(planner.tree().liveCount());
  const double gamma = 1.1 * 2.0 * std::sqrt(1.5) * std::sqrt(32.0 * 32.0 / M_PI);
  EXPECT_NEAR(planner.nearRadius(), gamma * std::sqrt(std::log(n) / n), 1e-9);
}

TEST(Goal, ErrorsForBadGoals) {
  const core::WallMap map = buildingMap();
  Params p;
  EXPECT_TRUE(Planner::goalError(p, map, Vec2(30, 30)).ok());
  EXPECT_FALSE(Planner::goalError(p, map, Vec2(40, 30)).ok());
  EXPECT_FALSE(Planner::goalError(p, map, Vec2(14, 14)).ok());  // on the corridor wall
  EXPECT_FALSE(Planner::goalError(p, map, Vec2(NAN, 3)).ok());
}

TEST(Invariants, CheckPathCanFail) {
  core::Rng rng(2);
  Params p;
  p.iterations = 3000;
  Planner planner(p, buildingMap(), Vec2(30, 30), rng);
  Path fake;
  fake.points = {Vec2(2, 2), Vec2(2, 20)};  // straight through the corridor wall
  fake.nodes = {planner.goalNode()};
  EXPECT_FALSE(checkPath(planner, fake, Vec2(2, 2)).empty());
  EXPECT_FALSE(checkPath(planner, Path{}, Vec2(2, 2)).empty());
}

}  // namespace
}  // namespace pecman::planner
