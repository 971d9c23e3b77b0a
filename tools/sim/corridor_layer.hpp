// CorridorLayer: the plug-in point for PECMAN Phase 4 (narrow-corridor
// coordination: King / flee / push) in the simulator loop.
//
// Each control step, after every agent has repaired its tree (Phase 3), the
// simulator hands the layer a view of all agents and gets one
// core::CoordCommand per agent back. The simulator then moves the agents:
//   kFollow  follow the planner's path (other robots are dynamic obstacles)
//   kKing    follow the planner's path; other robots are NOT obstacles for
//            its planner from the next step on (the King ignores them)
//   kFlee    drive straight towards `target` at up to `max_speed`
//   kPushed  displaced towards `target` this step (a push; may exceed the
//            agent's own speed), never through a wall
//   kHold    stand still
// The layer changes positions/targets only, never a planning tree; a pushed
// or fleeing agent's planner re-plans from wherever it ends up.
#pragma once

#include <span>
#include <vector>

#include "shared/core/fleet_types.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::sim {

struct AgentView {
  int id = 0;
  core::Vec2 pos{0.0, 0.0};
  core::Vec2 vel{0.0, 0.0};     ///< velocity of the last step [m/s]
  core::Vec2 goal{0.0, 0.0};
  double radius = 0.5;          ///< [m]
  double max_speed = 2.5;       ///< [m/s]
  bool active = true;           ///< false once at its goal (then it is not an obstacle)
  double dist_to_goal = 0.0;    ///< along its current path if it has one, else straight [m]
  const std::vector<core::Vec2>* path = nullptr;  ///< current path (robot first), may be empty
  const core::WallMap* known = nullptr;           ///< the agent's known walls
};

class CorridorLayer {
 public:
  virtual ~CorridorLayer() = default;
  /// `t` is the simulation time [s], `dt` the step. `truth` is the real map
  /// (used only to keep pushes and flees out of walls, as physics would).
  /// Writes one command per agent into `out` (same order as `agents`).
  virtual void step(double t, double dt, std::span<const AgentView> agents,
                    const core::WallMap& truth, std::span<core::CoordCommand> out) = 0;
};

}  // namespace pecman::sim
