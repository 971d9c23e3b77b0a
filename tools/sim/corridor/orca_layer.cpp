#include "tools/sim/corridor/orca_layer.hpp"

#include <algorithm>

#include "central/coord/geometry_util.hpp"

namespace pecman::sim::corridor {

void OrcaLayer::step(double, double dt, std::span<const AgentView> agents,
                     const core::WallMap& truth, std::span<core::CoordCommand> out) {
  const std::size_t n = agents.size();
  agents_.resize(n);
  vels_.assign(n, Vec2(0.0, 0.0));
  last_path_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const AgentView& v = agents[i];
    OrcaAgent& a = agents_[i];
    a.pos = v.pos;
    a.vel = v.active ? v.vel : Vec2(0.0, 0.0);
    a.radius = v.radius;
    a.max_speed = v.max_speed;
    a.active = true;  // parked agents stay physical neighbours ...
    a.reciprocal = v.active;  // ... that do not move out of the way
    a.pref_vel = Vec2(0.0, 0.0);
    if (!v.active) continue;
    if (v.path && v.path->size() >= 2) last_path_[i] = *v.path;
    const Vec2 carrot = last_path_[i].size() >= 2
                            ? coord::detail::carrot(last_path_[i], v.pos, lookahead_)
                            : v.goal;
    const Vec2 d = carrot - v.pos;
    const double to_goal = core::dist(v.pos, v.goal);
    if (d.norm() > 1e-9) a.pref_vel = d.normalized() * v.max_speed * std::min(1.0, to_goal / 1.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const AgentView& v = agents[i];
    if (!v.active) {
      out[i] = core::CoordCommand{core::CoordMode::kHold, v.pos, 0.0, -1};
      continue;
    }
    const core::WallMap* walls = v.known ? v.known : &truth;
    vels_[i] = orca_.velocity(agents_, i, walls, dt);
    const double speed = vels_[i].norm();
    if (speed < 1e-3) {
      out[i] = core::CoordCommand{core::CoordMode::kHold, v.pos, 0.0, -1};
    } else {
      out[i] = core::CoordCommand{core::CoordMode::kFlee, v.pos + vels_[i], speed, -1};
    }
  }
}

}  // namespace pecman::sim::corridor
