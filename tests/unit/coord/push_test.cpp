// King behaviour: push, chain push, scatter at a wall.
#include <gtest/gtest.h>

#include "coord_world.hpp"

namespace pecman::coord {
namespace {

using core::CoordMode;
using testing::makeCoordinator;
using testing::World;

// The King (index 0, top criticality) drives +x from the origin.
int addKing(World& w, Vec2 goal = Vec2(10, 0)) {
  const int k = w.add(Vec2(0, 0), goal);
  w.agents[k].criticality = 1.0;
  return k;
}

TEST(KingPush, TheBlockerIsPushedAheadAlongTheKingsHeading) {
  World w;
  const int k = addKing(w);
  const int b = w.add(Vec2(1.05, 0.0), Vec2(-10, 0));  // head-on, almost touching
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, k);
  // The King's next step would touch the blocker where it is now: it waits
  // this step (a real robot needs time to move away) ...
  EXPECT_EQ(w.out[k].mode, CoordMode::kHold);
  EXPECT_TRUE(r->king_waits);
  ASSERT_EQ(w.out[b].mode, CoordMode::kPushed);
  EXPECT_EQ(r->pushed, 1);
  EXPECT_EQ(r->chain, 1);
  const Vec2 t = w.out[b].target;
  EXPECT_GE(t.x() - 1.05, c.params().push_distance - 1e-9);
  EXPECT_NEAR(t.y(), 0.0, 1e-9) << "pushed straight back along the King's motion";
  const Vec2 king_next(2.5 * w.dt, 0.0);
  EXPECT_GE(core::dist(t, king_next), 1.0 + c.params().contact_margin - 1e-9);
  // ... and goes on once the blocker has moved.
  w.apply();
  r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(w.out[k].mode, CoordMode::kKing);
  EXPECT_FALSE(r->king_waits);
}

TEST(KingPush, AnAgentOutOfTheWayIsNotPushed) {
  World w;
  addKing(w);
  const int b = w.add(Vec2(1.0, 2.0), Vec2(1.0, 8.0));  // 2 m beside the path
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->pushed, 0);
  EXPECT_NE(w.out[b].mode, CoordMode::kPushed);
}

TEST(KingPush, ChainPushMovesEveryAgentInLine) {
  World w;
  addKing(w);
  const int b1 = w.add(Vec2(1.05, 0.0), Vec2(-10, 0));
  const int b2 = w.add(Vec2(2.1, 0.0), Vec2(-10, 1));
  const int b3 = w.add(Vec2(3.15, 0.0), Vec2(-10, -1));
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->chain, 3);
  EXPECT_EQ(r->scattered, 0);
  EXPECT_TRUE(r->king_waits) << "b1 is still where the King's step would touch it";
  for (const int i : {b1, b2, b3}) {
    ASSERT_EQ(w.out[i].mode, CoordMode::kPushed) << i;
    EXPECT_GT(w.out[i].target.x(), w.agents[i].pos.x());
  }
  // Nobody overlaps after the push.
  EXPECT_GE(core::dist(w.out[b1].target, w.out[b2].target), 1.0);
  EXPECT_GE(core::dist(w.out[b2].target, w.out[b3].target), 1.0);
}

TEST(KingPush, AChainAgainstAWallScattersTheFirstBlocker) {
  World w;
  addKing(w, Vec2(2.0, 0.0));
  w.wall(Vec2(3.7, -5), Vec2(3.7, 5));  // 0.55 m beyond the last agent's centre
  const int b1 = w.add(Vec2(1.05, 0.0), Vec2(-10, 0));
  const int b2 = w.add(Vec2(2.1, 0.0), Vec2(-10, 0.5));
  const int b3 = w.add(Vec2(3.15, 0.0), Vec2(-10, -0.5));
  Params p;
  p.flee_radius = 0.1;  // isolate the push: nobody flees
  Coordinator c = makeCoordinator(p);
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->scattered, 1);
  ASSERT_EQ(w.out[b1].mode, CoordMode::kPushed);
  const Vec2 d = w.out[b1].target - w.agents[b1].pos;
  EXPECT_NEAR(d.norm(), p.scatter_step, 1e-9);
  EXPECT_NEAR(std::abs(d.y()), p.scatter_step, 1e-9) << "sideways, not into the chain";
  EXPECT_NE(w.out[b2].mode, CoordMode::kPushed);
  EXPECT_NE(w.out[b3].mode, CoordMode::kPushed);
  EXPECT_TRUE(r->king_waits) << "the blocker is still in the King's way";
  EXPECT_EQ(w.out[0].mode, CoordMode::kHold);
}

TEST(KingPush, AParkedAgentIsAsGoodAsAWall) {
  World w;
  addKing(w, Vec2(2.0, 0.0));
  const int b = w.add(Vec2(1.05, 0.0), Vec2(-10, 0));
  const int parked = w.add(Vec2(2.2, 0.0), Vec2(2.2, 0.0));  // at its goal: inactive
  Params p;
  p.flee_radius = 0.1;
  Coordinator c = makeCoordinator(p);
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(w.agents[parked].active);
  EXPECT_EQ(r->scattered, 1) << "the blocker cannot be pushed into the parked agent";
  EXPECT_EQ(w.out[parked].mode, CoordMode::kFollow) << "a parked agent is never moved";
  ASSERT_EQ(w.out[b].mode, CoordMode::kPushed);
  EXPECT_GE(core::dist(w.out[b].target, w.agents[parked].pos), 1.0);
}

TEST(KingPush, AKingBehindAChainAtAWallStillReachesItsGoalWithoutContact) {
  World w;
  addKing(w, Vec2(2.0, 0.0));
  w.wall(Vec2(3.7, -5), Vec2(3.7, 5));
  for (const double x : {1.05, 2.1, 3.15}) w.add(Vec2(x, 0.0), Vec2(x, 0.0));  // parked at goals
  for (auto& a : w.agents) a.active = true;
  Coordinator c = makeCoordinator();
  double min_gap = 1e9;
  for (int s = 0; s < 200 && w.agents[0].active; ++s) {
    // Parked agents stay active (goal == position would deactivate them).
    for (std::size_t i = 1; i < w.agents.size(); ++i) w.agents[i].goal = Vec2(-10, 0);
    auto r = w.step(c);
    ASSERT_TRUE(r.ok());
    for (std::size_t i = 1; i < w.agents.size(); ++i) {
      if (w.out[i].mode == CoordMode::kFollow) w.out[i].mode = CoordMode::kHold;  // parked
    }
    w.apply();
    min_gap = std::min(min_gap, w.minGap());
  }
  w.sync();
  EXPECT_FALSE(w.agents[0].active) << "the King reached its goal";
  EXPECT_EQ(w.wall_refusals, 0) << "nobody was pushed into the wall";
  EXPECT_GE(min_gap, -1e-9) << "no two discs overlapped";
}

}  // namespace
}  // namespace pecman::coord
