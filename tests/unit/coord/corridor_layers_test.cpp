// The corridor scenario and the two CorridorLayer adapters (King, ORCA).
#include <gtest/gtest.h>

#include <vector>

#include "tools/sim/corridor/corridor_scenario.hpp"
#include "tools/sim/corridor/king_layer.hpp"
#include "tools/sim/corridor/orca_layer.hpp"

namespace pecman::sim::corridor {
namespace {

TEST(CorridorScenario, LayoutMatchesTheStressTest) {
  const CorridorSpec spec;
  auto s = makeCorridorScenario(spec, 6, 7);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->walls.size(), 10u);
  ASSERT_EQ(s->starts.size(), 6u);
  ASSERT_EQ(s->goals.size(), 6u);
  const double D = spec.room_depth, L = spec.corridor_length;
  int from_left = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const bool left = s->starts[i].x() < D;
    from_left += left;
    // Every goal is in the other room.
    EXPECT_EQ(left, s->goals[i].x() > D + L) << i;
    EXPECT_TRUE(s->walls.pointClear(s->starts[i], 0.5 + 0.5)) << i;
    EXPECT_TRUE(s->walls.pointClear(s->goals[i], 0.5 + 0.5)) << i;
  }
  EXPECT_EQ(from_left, 3);
  // The corridor is free 2 m wide and walled on both sides.
  const Vec2 mid(D + L / 2, spec.room_height / 2);
  EXPECT_NEAR(s->walls.nearestWallDistance(mid), spec.corridor_width / 2, 1e-9);
  EXPECT_TRUE(s->walls.segmentClear(Vec2(D - 1, mid.y()), Vec2(D + L + 1, mid.y()), 0.5));
  EXPECT_FALSE(s->walls.segmentClear(Vec2(D - 1, mid.y() + 2), Vec2(D + L + 1, mid.y() + 2), 0.0));
}

TEST(CorridorScenario, SeedsJitterDeterministically) {
  const CorridorSpec spec;
  auto a = makeCorridorScenario(spec, 6, 1);
  auto b = makeCorridorScenario(spec, 6, 1);
  auto c = makeCorridorScenario(spec, 6, 2);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->starts, b->starts);
  EXPECT_EQ(a->goals, b->goals);
  EXPECT_NE(a->starts, c->starts);
}

TEST(CorridorScenario, BadSpecsAreErrors) {
  CorridorSpec spec;
  auto r = makeCorridorScenario(spec, 9, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("agents"), std::string::npos);
  spec.corridor_width = 0.9;
  r = makeCorridorScenario(spec, 6, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("corridor_width"), std::string::npos);
}

// Two agents facing each other inside the corridor of the scenario.
struct Corridor {
  Corridor() : scenario(makeCorridorScenario(CorridorSpec{}, 2, 1).value()) {
    paths = {{Vec2(10, 5), Vec2(23, 5)}, {Vec2(13, 5), Vec2(1, 5)}};
    for (int i = 0; i < 2; ++i) {
      AgentView v;
      v.id = i;
      v.pos = paths[i].front();
      v.goal = paths[i].back();
      v.path = &paths[i];
      v.dist_to_goal = core::dist(v.pos, v.goal);
      v.known = &scenario.walls;
      views.push_back(v);
    }
  }
  Scenario scenario;
  std::vector<std::vector<Vec2>> paths;
  std::vector<AgentView> views;
  std::vector<core::CoordCommand> out = std::vector<core::CoordCommand>(2);
};

TEST(KingLayerAdapter, InTheCorridorTheKingGoesAndTheOtherRetreats) {
  Corridor c;
  coord::Params p;
  auto layer = KingLayer::create(p);
  ASSERT_TRUE(layer.ok());
  (*layer)->setPrioritySources({0.0, 1.0}, {}, {});  // agent 1 is the King
  (*layer)->step(0.0, 0.05, c.views, c.scenario.walls, c.out);
  EXPECT_TRUE((*layer)->error().empty());
  EXPECT_EQ(c.out[1].mode, core::CoordMode::kKing);
  EXPECT_EQ(c.out[0].king, 1);
  ASSERT_EQ(c.out[0].mode, core::CoordMode::kFlee);
  EXPECT_LT(c.out[0].target.x(), c.views[0].pos.x()) << "backs out the way it came";
  EXPECT_NEAR(c.out[0].target.y(), 5.0, 0.4);
  EXPECT_EQ((*layer)->lastReport().fleeing, 1);
}

TEST(KingLayerAdapter, InvalidParamsAreRejected) {
  coord::Params p;
  p.flee_step = 0.0;
  auto layer = KingLayer::create(p);
  ASSERT_FALSE(layer.ok());
  EXPECT_NE(layer.error().message.find("flee_step"), std::string::npos);
}

TEST(OrcaLayerAdapter, HeadOnInTheCorridorSlowsBothAndSendsTheirVelocities) {
  Corridor c;
  c.views[0].vel = Vec2(2.5, 0);
  c.views[1].vel = Vec2(-2.5, 0);
  OrcaLayer layer(OrcaParams{});
  layer.step(0.0, 0.05, c.views, c.scenario.walls, c.out);
  for (int i = 0; i < 2; ++i) {
    const Vec2 v = layer.lastVelocities()[i];
    EXPECT_LT(v.norm(), 2.5 - 0.1) << "head-on within the horizon: slower than preferred";
    if (c.out[i].mode == core::CoordMode::kFlee) {
      EXPECT_NEAR(c.out[i].max_speed, v.norm(), 1e-12);
      EXPECT_NEAR((c.out[i].target - (c.views[i].pos + v)).norm(), 0.0, 1e-12);
    } else {
      EXPECT_EQ(c.out[i].mode, core::CoordMode::kHold);
      EXPECT_LT(v.norm(), 1e-3);
    }
  }
  // Preferred velocities point along the paths at full speed.
  EXPECT_NEAR(layer.lastAgents()[0].pref_vel.x(), 2.5, 1e-9);
  EXPECT_NEAR(layer.lastAgents()[1].pref_vel.x(), -2.5, 1e-9);
}

TEST(OrcaLayerAdapter, ParkedAgentsHoldAndFreeAgentsGoFullSpeed) {
  Corridor c;
  c.views[1].active = false;            // parked
  c.views[1].pos = Vec2(22, 8);         // far away
  OrcaLayer layer(OrcaParams{});
  layer.step(0.0, 0.05, c.views, c.scenario.walls, c.out);
  EXPECT_EQ(c.out[1].mode, core::CoordMode::kHold);
  ASSERT_EQ(c.out[0].mode, core::CoordMode::kFlee);
  EXPECT_NEAR(c.out[0].max_speed, 2.5, 1e-9);
}

}  // namespace
}  // namespace pecman::sim::corridor
