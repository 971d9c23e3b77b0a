// Standoffs between followers far from the King: two robots face to face,
// each stopped by the other (the onboard stop zone), are resolved by the
// lower-priority one yielding; with the resolution off they wait for ever.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coord_world.hpp"

namespace pecman::coord {
namespace {

using core::CoordMode;
using testing::makeCoordinator;
using testing::World;

struct Meeting {
  World w;
  int a = -1, b = -1;
  int standoffs = 0, yield_steps = 0;
  std::vector<core::CoordCommand> said;  // the layer's last commands (before the zone stop)
  Meeting() {
    // The King crawls along y = -15, far beyond its flee radius from the two.
    const int k = w.add(Vec2(-15, -15), Vec2(15, -15), 0.5, 0.1);
    w.agents[k].criticality = 1.0;
    a = w.add(Vec2(0, 10), Vec2(10, 10));    // 10 m from its goal
    b = w.add(Vec2(2, 10), Vec2(-6, 10));    // 8 m: it has the priority
  }
  /// What the onboard stop zone does: a following robot does not move
  /// towards another robot that is ahead of it within 1.6 m (lateral
  /// offset under 1 m); flee and hold pass.
  bool zoneStops(int i) const {
    const AgentState& s = w.agents[i];
    const Vec2 dir = detail::unitOrZero(s.goal - s.pos);
    for (std::size_t j = 0; j < w.agents.size(); ++j) {
      if (static_cast<int>(j) == i) continue;
      const Vec2 q = w.agents[j].pos - s.pos;
      const double ahead = q.dot(dir), lateral = std::abs(core::cross(dir, q));
      if (ahead > 0.0 && ahead < 1.6 && lateral < 1.0) return true;
    }
    return false;
  }
  void run(Coordinator& c, double seconds) {
    for (int s = 0; s < static_cast<int>(seconds / w.dt); ++s) {
      auto r = w.step(c);
      ASSERT_TRUE(r.ok()) << r.error().message;
      standoffs += r->standoffs;
      yield_steps += r->yielding;
      said = w.out;
      for (const int i : {a, b}) {
        if (w.out[i].mode == CoordMode::kFollow && zoneStops(i)) w.out[i].mode = CoordMode::kHold;
      }
      w.apply();
      ASSERT_GT(w.minGap(), 0.0) << "contact at t = " << w.t;
    }
  }
};

TEST(Standoff, TwoFollowersFaceToFaceBothArrive) {
  Meeting m;
  Coordinator c = makeCoordinator();
  m.run(c, 20.0);
  EXPECT_FALSE(m.w.agents[m.a].active) << "a reached its goal";
  EXPECT_FALSE(m.w.agents[m.b].active) << "b reached its goal";
  EXPECT_EQ(m.standoffs, 1);
  EXPECT_GT(m.yield_steps, 0);
}

TEST(Standoff, TheLowerPriorityOneYieldsOnlyAfterBothStalledLongEnough) {
  Meeting m;
  Params p;
  Coordinator c = makeCoordinator(p);
  // They close the 2 m gap to the zone's 1.6 m in 0.1 s; then both stall.
  m.run(c, p.standoff_s - 0.2);
  EXPECT_EQ(m.standoffs, 0);
  m.run(c, 0.5);
  EXPECT_EQ(m.standoffs, 1);
  EXPECT_NE(m.said[m.a].mode, CoordMode::kFollow) << "a (farther from its goal) yields";
  EXPECT_EQ(m.said[m.b].mode, CoordMode::kFollow);
}

TEST(Standoff, SwitchedOffTheyWaitForEver) {
  Meeting m;
  Params p;
  p.standoff_s = 0.0;
  Coordinator c = makeCoordinator(p);
  m.run(c, 20.0);
  EXPECT_TRUE(m.w.agents[m.a].active);
  EXPECT_TRUE(m.w.agents[m.b].active);
  EXPECT_EQ(m.standoffs, 0);
  EXPECT_LT(core::dist(m.w.agents[m.a].pos, m.w.agents[m.b].pos), 2.0);
}

// The King stopped by an agent that holds beside its path: outside the
// King's tube (so the King layer only tells it to hold) but inside the
// King's stop zone (the rectangle ahead, widened by the agent's radius).
TEST(Standoff, AnAgentHoldingInsideTheKingsStopZoneMovesAway) {
  for (const double standoff_s : {2.0, 0.0}) {
    World w;
    const int k = w.add(Vec2(0, 0), Vec2(15, 0));
    w.agents[k].criticality = 1.0;
    const int a = w.add(Vec2(0.9, 1.35), Vec2(-10, 1.35));
    Params p;
    p.standoff_s = standoff_s;
    Coordinator c = makeCoordinator(p);
    int yields = 0;
    for (int s = 0; s < 200; ++s) {
      auto r = w.step(c);
      ASSERT_TRUE(r.ok());
      yields += r->standoffs;
      const Vec2 q = w.agents[a].pos - w.agents[k].pos;
      if (w.out[k].mode == CoordMode::kKing && q.x() > 0.0 && q.x() < 1.8 && std::abs(q.y()) < 1.4) {
        w.out[k].mode = CoordMode::kHold;  // the King's stop zone
      }
      w.apply();
      ASSERT_GT(w.minGap(), 0.0);
    }
    if (standoff_s > 0.0) {
      EXPECT_EQ(yields, 1);
      EXPECT_GT(w.agents[k].pos.x(), 10.0) << "the King got past after " << p.standoff_s << " s";
    } else {
      EXPECT_EQ(yields, 0);
      EXPECT_EQ(w.agents[k].pos.x(), 0.0) << "switched off: the King waits for ever";
    }
  }
}

TEST(Standoff, MovingFollowersNeverYield) {
  World w;
  const int k = w.add(Vec2(-15, -15), Vec2(15, -15), 0.5, 0.1);
  w.agents[k].criticality = 1.0;
  const int a = w.add(Vec2(0, 10), Vec2(10, 10));
  const int b = w.add(Vec2(0, 11.2), Vec2(10, 11.2));  // side by side, same way
  Coordinator c = makeCoordinator();
  for (int s = 0; s < 60; ++s) {
    auto r = w.step(c);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->standoffs, 0);
    EXPECT_EQ(w.out[a].mode, CoordMode::kFollow);
    EXPECT_EQ(w.out[b].mode, CoordMode::kFollow);
    w.apply();
  }
}

TEST(Standoff, BadParametersNameTheField) {
  Params p;
  p.standoff_radius = 0.0;
  auto c = Coordinator::create(p);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("standoff_radius"), std::string::npos);
  p = Params{};
  p.standoff_s = -1.0;
  c = Coordinator::create(p);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("standoff_s"), std::string::npos);
}

}  // namespace
}  // namespace pecman::coord
