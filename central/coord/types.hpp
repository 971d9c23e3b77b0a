// Plain input/output types of the corridor-coordination layer.
//
// Frames: every position is in one map frame [m]; velocities [m/s].
#pragma once

#include <cstdint>
#include <span>

#include "shared/core/geometry.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::coord {

using core::Vec2;

/// One robot as the coordinator sees it this step.
struct AgentState {
  int id = 0;                   ///< stable identity (the King is remembered by id)
  Vec2 pos{0.0, 0.0};
  Vec2 vel{0.0, 0.0};           ///< velocity of the last step [m/s]
  Vec2 goal{0.0, 0.0};
  double radius = 0.5;          ///< disc radius [m], > 0
  double max_speed = 2.5;       ///< [m/s], > 0
  /// false once at its goal: parked. A parked agent is never King, never
  /// pushed and never told to move, but it is still physically there: no
  /// push, scatter or flee moves anyone into it.
  bool active = true;
  /// Remaining distance to the goal [m] (along the path if known). NaN: use
  /// the straight-line distance.
  double dist_to_goal = 0.0;
  /// Current planned path, robot position first (may be empty: no path).
  std::span<const Vec2> path;
  double criticality = 0.0;     ///< task criticality (higher = more important)
  double battery = 1.0;         ///< battery level, 0..1
  double health = 1.0;          ///< health, 0..1
};

struct Input {
  double t = 0.0;                      ///< time [s] (reports only)
  double dt = 0.05;                    ///< control step [s], > 0
  std::span<const AgentState> agents;
  /// Walls used to keep pushes, scatters and flees out of walls (the true
  /// map in simulation, the fleet map on the server). nullptr: no walls.
  const core::WallMap* walls = nullptr;
};

/// What happened in one step (counts; for logs, rendering and tests).
struct StepReport {
  int king = -1;            ///< index (into Input::agents) of the King, -1 if none
  int king_id = -1;         ///< its id
  bool crowned = false;     ///< a new King was crowned this step
  int pushed = 0;           ///< agents displaced by a (chain) push
  int chain = 0;            ///< longest push chain this step (1 = the blocker alone)
  int scattered = 0;        ///< first blockers scattered sideways
  int fleeing = 0;          ///< agents fleeing (including inherited flees)
  int inherited = 0;        ///< of those, made to flee by another fleeing agent
  int holding = 0;          ///< agents told to hold (out of the King's way, boxed in, guarded)
  int guarded = 0;          ///< of those, stopped by the guard (their next step would hit an agent)
  bool king_waits = false;  ///< the King holds this step (its blocker could not be moved)
  int yielding = 0;         ///< agents yielding in a standoff (flee or hold)
  int standoffs = 0;        ///< standoffs found this step (a yield began)
};

}  // namespace pecman::coord
