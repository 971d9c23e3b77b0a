#include "tools/sim/corridor/king_layer.hpp"

namespace pecman::sim::corridor {

core::Result<std::unique_ptr<KingLayer>> KingLayer::create(const coord::Params& params) {
  auto c = coord::Coordinator::create(params);
  if (!c) return c.error();
  return std::unique_ptr<KingLayer>(new KingLayer(std::move(c.value())));
}

void KingLayer::setPrioritySources(std::vector<double> criticality, std::vector<double> battery,
                                   std::vector<double> health) {
  criticality_ = std::move(criticality);
  battery_ = std::move(battery);
  health_ = std::move(health);
}

void KingLayer::step(double t, double dt, std::span<const AgentView> agents,
                     const core::WallMap& truth, std::span<core::CoordCommand> out) {
  states_.resize(agents.size());
  auto pick = [](const std::vector<double>& v, std::size_t i, double fallback) {
    return i < v.size() ? v[i] : fallback;
  };
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const AgentView& v = agents[i];
    coord::AgentState& s = states_[i];
    s.id = v.id;
    s.pos = v.pos;
    s.vel = v.vel;
    s.goal = v.goal;
    s.radius = v.radius;
    s.max_speed = v.max_speed;
    s.active = v.active;
    s.dist_to_goal = v.dist_to_goal;
    s.path = v.path ? std::span<const core::Vec2>(*v.path) : std::span<const core::Vec2>();
    s.criticality = pick(criticality_, i, 0.0);
    s.battery = pick(battery_, i, 1.0);
    s.health = pick(health_, i, 1.0);
  }
  coord::Input in;
  in.t = t;
  in.dt = dt;
  in.agents = states_;
  in.walls = &truth;
  auto r = coord_.step(in, out);
  if (r) {
    report_ = *r;
    return;
  }
  if (error_.empty()) error_ = r.error().message;
  for (std::size_t i = 0; i < out.size() && i < agents.size(); ++i) {
    out[i] = core::CoordCommand{core::CoordMode::kHold, agents[i].pos, 0.0, -1};
  }
}

}  // namespace pecman::sim::corridor
