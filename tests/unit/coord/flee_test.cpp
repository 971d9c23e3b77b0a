// Non-King behaviour: flee (left, right, first non-wall direction), hold,
// follow beyond the flee radius, flee inheritance.
#include <gtest/gtest.h>

#include "coord_world.hpp"

namespace pecman::coord {
namespace {

using core::CoordMode;
using testing::makeCoordinator;
using testing::World;

int addKing(World& w) {
  const int k = w.add(Vec2(0, 0), Vec2(15, 0));
  w.agents[k].criticality = 1.0;
  return k;
}

TEST(Flee, AnAgentOnTheKingsPathFleesToItsOwnSide) {
  World w;
  addKing(w);
  const int a = w.add(Vec2(3.0, 0.2), Vec2(-10, 0.2));  // slightly left of the path
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(w.out[a].mode, CoordMode::kFlee);
  EXPECT_EQ(r->fleeing, 1);
  EXPECT_GT(w.out[a].target.y(), 0.2 + 0.5) << "left";
  EXPECT_NEAR(w.out[a].target.x(), 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.out[a].max_speed, 0.0) << "its own speed limit";
}

TEST(Flee, WithTheLeftSideWalledItFleesRight) {
  World w;
  addKing(w);
  w.wall(Vec2(-5, 1.0), Vec2(15, 1.0));
  const int a = w.add(Vec2(3.0, 0.2), Vec2(-10, 0.2));
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(w.out[a].mode, CoordMode::kFlee);
  EXPECT_LT(w.out[a].target.y(), 0.2 - 0.5) << "right";
}

// The King's path between walls at y = +-half_width, an agent at `at`
// heading back past the King; one step. Returns the agent's flee vector
// (target - position); fails the test unless it flees.
Vec2 fleeInHall(World& w, Coordinator& c, double half_width, Vec2 at, int& agent) {
  w.wall(Vec2(-5, half_width), Vec2(15, half_width));
  w.wall(Vec2(-5, -half_width), Vec2(15, -half_width));
  agent = w.add(at, Vec2(-10, at.y()));
  auto r = w.step(c);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(w.out[agent].mode, CoordMode::kFlee);
  return w.out[agent].target - w.agents[agent].pos;
}

TEST(Flee, InACorridorItRetreatsAlongTheKingsPath) {
  World w;
  addKing(w);
  Coordinator c = makeCoordinator();
  int a = -1;
  const Vec2 d = fleeInHall(w, c, 1.0, Vec2(3.0, 0.0), a);
  EXPECT_GT(d.x(), 0.9 * c.params().flee_step) << "away from the King, down the corridor";
  EXPECT_LT(std::abs(d.y()), 0.4);
}

// A hall a little too narrow to leave the King's path sideways: walls at
// y = +-1.75, agents of radius 0.5, tube clearance 0.5 + 0.5 + 0.3 = 1.3 m.
// A 1 m probe to the left from y = 0.2 passes (0.2 + 1 + 0.5 <= 1.75), yet
// no spot on that side is 1.3 m off the path. Before, the agent fled left,
// stopped at the wall short of clearing, fled right, and so on: it swung
// across the King's path for ever (seen in a 4-robot soak, the King stopped
// by its stop zone). Now it retreats along the path, and stays on it while
// walked with the layer's commands.
TEST(Flee, WhenNoSideLeavesTheTubeItRetreatsAlongThePathInsteadOfSwinging) {
  World w;
  const int k = addKing(w);
  Coordinator c = makeCoordinator();
  int a = -1;
  const Vec2 d = fleeInHall(w, c, 1.75, Vec2(3.0, 0.2), a);
  EXPECT_GT(d.x(), 0.9 * c.params().flee_step) << "away from the King along its path, not sideways: " << d.x() << ", " << d.y();
  // Walked: it never turns back across the path, and the King is never touched.
  double min_y = w.agents[a].pos.y(), max_y = min_y;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(w.step(c).ok());
    w.apply();
    w.agents[k].pos = Vec2(0, 0);  // a King stopped by its stop zone: the case that deadlocked
    w.agents[k].vel = Vec2(0, 0);
    min_y = std::min(min_y, w.agents[a].pos.y());
    max_y = std::max(max_y, w.agents[a].pos.y());
  }
  EXPECT_LT(max_y - min_y, 0.5) << "swung across the path: y in [" << min_y << ", " << max_y << "]";
  EXPECT_GT(w.agents[a].pos.x(), 4.5) << "retreated along the path (to the flee radius, 5 m)";
}

TEST(Flee, OutOfTheWayItHoldsAndBeyondTheRadiusItFollows) {
  World w;
  addKing(w);
  const int beside = w.add(Vec2(2.0, 3.0), Vec2(2.0, 10.0));  // 3 m off the path, 3.6 m away
  const int far = w.add(Vec2(7.0, 0.0), Vec2(-10, 0.0));      // on the path but 7 m away
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(w.out[beside].mode, CoordMode::kHold);
  EXPECT_EQ(w.out[far].mode, CoordMode::kFollow);
  EXPECT_EQ(r->holding, 1);
}

TEST(Flee, TheAgentInAFleeingAgentsWayFleesToo) {
  World w;
  addKing(w);
  w.wall(Vec2(-5, 1.0), Vec2(15, 1.0));
  w.wall(Vec2(-5, -1.0), Vec2(15, -1.0));
  const int front = w.add(Vec2(4.5, 0.0), Vec2(-4, 0.0));
  const int behind = w.add(Vec2(5.6, 0.0), Vec2(-4, 0.0));  // 5.6 m: beyond the flee radius
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(w.out[front].mode, CoordMode::kFlee);
  ASSERT_EQ(w.out[behind].mode, CoordMode::kFlee) << "inherited";
  EXPECT_EQ(r->inherited, 1);
  EXPECT_GT(w.out[behind].target.x(), w.agents[behind].pos.x());
}

TEST(Guard, FollowersAboutToTouchHold) {
  World w;
  addKing(w);
  // Far from the King (> 5 m): two followers head-on, 1.1 m apart.
  const int a = w.add(Vec2(0, 10.0), Vec2(10, 10.0));
  const int b = w.add(Vec2(1.1, 10.0), Vec2(-10, 10.0));
  w.agents[a].vel = Vec2(2.5, 0);
  w.agents[b].vel = Vec2(-2.5, 0);
  Coordinator guarded = makeCoordinator();
  auto r = w.step(guarded);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(w.out[a].mode, CoordMode::kHold);
  EXPECT_GE(r->guarded, 1);
  Params p;
  p.guard_followers = false;
  Coordinator plain = makeCoordinator(p);
  r = w.step(plain);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(w.out[a].mode, CoordMode::kFollow);
  EXPECT_EQ(w.out[b].mode, CoordMode::kFollow);
}

TEST(Flee, FleeingClearsThePathBeforeTheKingArrives) {
  // Open room: three agents standing on the King's path. Run the loop; the
  // King never touches anyone and reaches its goal.
  World w;
  addKing(w);
  w.add(Vec2(4.0, 0.0), Vec2(-10, 0.0));
  w.add(Vec2(7.0, 0.3), Vec2(-10, 0.3));
  w.add(Vec2(10.0, -0.3), Vec2(-10, -0.3));
  Coordinator c = makeCoordinator();
  double min_gap = 1e9;
  int steps = 0;
  for (; steps < 400 && w.agents[0].active; ++steps) {
    ASSERT_TRUE(w.step(c).ok());
    w.apply();
    min_gap = std::min(min_gap, w.minGap());
  }
  w.sync();
  EXPECT_FALSE(w.agents[0].active);
  EXPECT_GE(min_gap, -1e-9);
  EXPECT_LT(steps * w.dt, 15.0 / 2.5 + 3.0) << "the King was barely slowed down";
}

}  // namespace
}  // namespace pecman::coord
