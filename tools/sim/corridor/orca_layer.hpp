// OrcaLayer: the reactive baseline as a sim::CorridorLayer. Each active
// agent's preferred velocity points at the pure-pursuit carrot of its planned
// path (the last non-empty path it had; straight at the goal before it ever
// had one) at full speed, slowing down over the last metre to its goal
// (|v_pref| = max_speed * min(1, d_goal / 1 m)). ORCA turns that into a new
// velocity v, which is sent as kFlee towards pos + v * 1 s with max_speed =
// |v| (the simulator then moves the agent by v * dt); |v| < 1 mm/s is kHold.
// Walls come from each agent's own known map (what its LiDAR has seen);
// parked agents (at their goals) are neighbours with zero velocity.
#pragma once

#include <vector>

#include "tools/sim/corridor/orca.hpp"
#include "tools/sim/corridor_layer.hpp"

namespace pecman::sim::corridor {

class OrcaLayer final : public CorridorLayer {
 public:
  /// `lookahead`: carrot distance along the path [m].
  explicit OrcaLayer(const OrcaParams& params, double lookahead = 1.0)
      : orca_(params), lookahead_(lookahead) {}

  void step(double t, double dt, std::span<const AgentView> agents, const core::WallMap& truth,
            std::span<core::CoordCommand> out) override;

  /// The preferred and the ORCA velocities of the last step (for tests and
  /// rendering), by agent index.
  const std::vector<OrcaAgent>& lastAgents() const { return agents_; }
  const std::vector<core::Vec2>& lastVelocities() const { return vels_; }

 private:
  Orca orca_;
  double lookahead_;
  std::vector<OrcaAgent> agents_;
  std::vector<core::Vec2> vels_;
  std::vector<std::vector<core::Vec2>> last_path_;  // by agent index
};

}  // namespace pecman::sim::corridor
