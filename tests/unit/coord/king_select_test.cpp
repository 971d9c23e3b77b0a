// King selection, input validation and parameters.
#include <gtest/gtest.h>

#include <set>

#include "coord_world.hpp"

namespace pecman::coord {
namespace {

using testing::makeCoordinator;
using testing::World;

TEST(CoordParams, DefaultsAreValid) { EXPECT_TRUE(Params{}.validate().ok()); }

TEST(CoordParams, ErrorsNameTheField) {
  Params p;
  p.flee_radius = -1.0;
  auto r = p.validate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("flee_radius"), std::string::npos) << r.error().message;

  p = Params{};
  p.scatter_step = std::nan("");
  r = p.validate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("scatter_step"), std::string::npos);

  p = Params{};
  p.push_distance = -0.1;
  r = p.validate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("push_distance"), std::string::npos);

  p = Params{};
  p.weights.battery = std::numeric_limits<double>::infinity();
  r = p.validate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("weights.battery"), std::string::npos);

  p = Params{};
  p.max_chain = 0;
  EXPECT_FALSE(p.validate().ok());
  EXPECT_FALSE(Coordinator::create(p).ok());
}

TEST(CoordInput, BadInputIsAnErrorNamingTheAgent) {
  World w;
  w.add(Vec2(0, 0), Vec2(5, 0));
  w.add(Vec2(3, 3), Vec2(-5, 0));
  Coordinator c = makeCoordinator();
  w.sync();
  std::vector<core::CoordCommand> out(1);
  Input in;
  in.agents = w.agents;
  auto r = c.step(in, out);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("commands"), std::string::npos) << r.error().message;

  out.resize(2);
  w.agents[1].pos = Vec2(std::nan(""), 0);
  in.agents = w.agents;
  r = c.step(in, out);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("agents[1]"), std::string::npos) << r.error().message;

  w.agents[1].pos = Vec2(3, 3);
  w.agents[1].id = w.agents[0].id;
  in.agents = w.agents;
  r = c.step(in, out);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("id"), std::string::npos);

  w.agents[1].id = 99;
  in.agents = w.agents;
  in.dt = 0.0;
  r = c.step(in, out);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("dt"), std::string::npos);
}

TEST(KingSelection, HighestCriticalityIsCrowned) {
  World w;
  w.add(Vec2(-10, 10), Vec2(-10, -10));
  const int vip = w.add(Vec2(10, 10), Vec2(10, -10));
  w.add(Vec2(0, 10), Vec2(0, -10));
  w.agents[vip].criticality = 2.0;
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, vip);
  EXPECT_EQ(r->king_id, w.agents[vip].id);
  EXPECT_TRUE(r->crowned);
  EXPECT_EQ(w.out[vip].mode, core::CoordMode::kKing);
  for (const auto& cmd : w.out) EXPECT_EQ(cmd.king, vip);
}

TEST(KingSelection, ConfigurablePrioritySources) {
  World w;
  const int near = w.add(Vec2(-10, 10), Vec2(-10, 5));    // 5 m to go
  const int charged = w.add(Vec2(10, 10), Vec2(10, -10)); // 20 m to go
  w.agents[near].battery = 0.2;
  w.agents[charged].battery = 1.0;
  Coordinator by_distance = makeCoordinator();  // default: nearest to its goal first
  auto r = w.step(by_distance);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, near);

  Params p;
  p.weights.distance = 0.0;
  p.weights.battery = 10.0;
  Coordinator by_battery = makeCoordinator(p);
  r = w.step(by_battery);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, charged);

  p = Params{};
  p.weights.distance = 0.0;
  p.weights.health = 10.0;
  w.agents[near].health = 0.9;
  w.agents[charged].health = 0.3;
  Coordinator by_health = makeCoordinator(p);
  r = w.step(by_health);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, near);
}

TEST(KingSelection, TheKingKeepsTheCrownUntilItsGoalThenTheNextIsCrowned) {
  World w;
  const int a = w.add(Vec2(-10, 0), Vec2(-10, -3));   // 3 m: first King
  const int b = w.add(Vec2(10, 0), Vec2(10, -6));     // 6 m: next
  w.add(Vec2(0, 10), Vec2(0, -10));                   // 20 m: last
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, a);
  // The King's priority drops below b's (it got further from its goal):
  // it stays King anyway.
  w.agents[a].pos = Vec2(-10, 8);
  r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, a);
  EXPECT_FALSE(r->crowned);
  // It reaches its goal: b is crowned.
  w.agents[a].pos = w.agents[a].goal;
  r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(w.agents[a].active);
  EXPECT_EQ(r->king, b);
  EXPECT_TRUE(r->crowned);
  EXPECT_EQ(w.out[b].mode, core::CoordMode::kKing);
}

TEST(KingSelection, TiesAreBrokenBySeededDraw) {
  // Three agents with the same priority.
  auto kingFor = [](std::uint64_t seed) {
    World w;
    w.add(Vec2(-10, 0), Vec2(-10, 5));
    w.add(Vec2(10, 0), Vec2(10, 5));
    w.add(Vec2(0, -10), Vec2(5, -10));
    Params p;
    p.seed = seed;
    Coordinator c = makeCoordinator(p);
    auto r = w.step(c);
    EXPECT_TRUE(r.ok());
    return r.ok() ? r->king : -2;
  };
  std::set<int> seen;
  for (std::uint64_t s = 1; s <= 60; ++s) {
    const int k = kingFor(s);
    EXPECT_EQ(k, kingFor(s)) << "same seed, same King";
    seen.insert(k);
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2})) << "every tied agent gets crowned for some seed";
}

TEST(KingSelection, NoActiveAgentMeansNoKing) {
  World w;
  w.add(Vec2(0, 0), Vec2(0, 0));
  Coordinator c = makeCoordinator();
  auto r = w.step(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->king, -1);
  EXPECT_EQ(w.out[0].king, -1);
}

}  // namespace
}  // namespace pecman::coord
