// A tiny hand-built world for the coordination tests: agents with straight
// (or given) paths, optional walls, and a minimal integrator that applies the
// layer's commands the way the simulator does (King/Follow: along the path at
// full speed; Flee: straight to the target; Pushed: to the target; Hold: stay).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "central/coord/coordinator.hpp"
#include "central/coord/geometry_util.hpp"

namespace pecman::coord::testing {

struct World {
  explicit World(core::Box bounds = core::Box{Vec2(-20, -20), Vec2(20, 20)}) : walls(bounds) {}

  core::WallMap walls;
  std::vector<AgentState> agents;
  std::vector<std::vector<Vec2>> paths;
  std::vector<core::CoordCommand> out;
  double dt = 0.05;
  double t = 0.0;
  int wall_refusals = 0;

  int add(Vec2 pos, Vec2 goal, double radius = 0.5, double speed = 2.5) {
    AgentState a;
    a.id = static_cast<int>(agents.size()) + 10;  // ids differ from indices on purpose
    a.pos = pos;
    a.goal = goal;
    a.radius = radius;
    a.max_speed = speed;
    agents.push_back(a);
    paths.push_back({pos, goal});
    return static_cast<int>(agents.size()) - 1;
  }
  void wall(Vec2 a, Vec2 b) { ASSERT_TRUE(walls.addWall(core::Segment{a, b}).ok()); }

  /// Refreshes spans, distances and activity (straight paths to the goal).
  void sync() {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      AgentState& a = agents[i];
      if (core::dist(a.pos, a.goal) < 0.1) a.active = false;
      paths[i] = {a.pos, a.goal};
      a.path = paths[i];
      a.dist_to_goal = core::dist(a.pos, a.goal);
    }
  }

  core::Result<StepReport> step(Coordinator& c) {
    sync();
    out.assign(agents.size(), core::CoordCommand{});
    Input in;
    in.t = t;
    in.dt = dt;
    in.agents = agents;
    in.walls = &walls;
    return c.step(in, out);
  }

  /// Applies `out` (the last step's commands).
  void apply() {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      AgentState& a = agents[i];
      if (!a.active) continue;
      Vec2 to = a.pos;
      switch (out[i].mode) {
        case core::CoordMode::kKing:
        case core::CoordMode::kFollow: {
          const Vec2 d = a.goal - a.pos;
          to = a.pos + d * std::min(1.0, a.max_speed * dt / std::max(d.norm(), 1e-12));
          break;
        }
        case core::CoordMode::kFlee: {
          const Vec2 d = out[i].target - a.pos;
          to = a.pos + d * std::min(1.0, a.max_speed * dt / std::max(d.norm(), 1e-12));
          break;
        }
        case core::CoordMode::kPushed: to = out[i].target; break;
        case core::CoordMode::kHold: break;
      }
      if (detail::moveClear(&walls, a.pos, to, a.radius)) {
        a.vel = (to - a.pos) / dt;
        a.pos = to;
      } else {
        ++wall_refusals;
        a.vel = Vec2(0, 0);
      }
    }
    t += dt;
  }

  /// Smallest gap (centre distance minus radii) between active agents.
  double minGap() const {
    double g = 1e9;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      for (std::size_t j = i + 1; j < agents.size(); ++j) {
        if (!agents[i].active || !agents[j].active) continue;
        g = std::min(g, core::dist(agents[i].pos, agents[j].pos) - agents[i].radius -
                            agents[j].radius);
      }
    }
    return g;
  }
};

inline Coordinator makeCoordinator(Params p = {}) {
  auto c = Coordinator::create(p);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
  return std::move(c.value());
}

}  // namespace pecman::coord::testing
