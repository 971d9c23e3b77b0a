// Parameters of the narrow-corridor coordination layer (PECMAN Phase 4:
// Global King / flee / chain push / scatter). Distances in metres, speeds in
// m/s. Defaults: the paper's 5 m flee radius; the rest are the project's
// documented choices (docs/COORDINATION.md).
#pragma once

#include <cstdint>

#include "shared/core/result.hpp"

namespace pecman::coord {

/// Weights of the King priority. An agent's priority is
///   criticality_weight * criticality + distance_weight * dist_to_goal
///   + battery_weight * battery + health_weight * health
/// and the highest wins. A negative distance_weight makes the agent nearest
/// to its goal the most important one (the default: it frees the corridor
/// soonest).
struct PriorityWeights {
  double criticality = 100.0;  ///< per unit of task criticality
  double distance = -1.0;      ///< per metre of remaining distance to the goal
  double battery = 0.0;        ///< per unit of battery level (0..1)
  double health = 0.0;         ///< per unit of health (0..1)
};

struct Params {
  /// A non-King agent closer than this to the King flees (paper: 5 m).
  double flee_radius = 5.0;
  /// Smallest displacement of a pushed blocker per push [m]; a push moves the
  /// blocker at least this far (more if that is needed to clear the King).
  double push_distance = 0.25;
  /// Sideways displacement per step of a scattered first blocker [m].
  double scatter_step = 0.25;
  /// Gap kept between discs when pushing (contact = radii sum + margin) [m].
  double contact_margin = 0.05;
  /// A fleeing agent stops (holds) once it is this far beyond contact with
  /// the King's path tube [m].
  double flee_margin = 0.3;
  /// Length of the straight flee probe: a flee direction is usable if this
  /// segment from the agent is free of walls [m].
  double flee_step = 1.0;
  /// Part of the King's path ahead that fleeing agents clear [m].
  double path_horizon = 10.0;
  /// Carrot distance used to predict the King's heading [m] (the follower's
  /// pure-pursuit lookahead).
  double lookahead = 1.0;
  /// Priorities closer than this count as a tie (broken by a seeded draw).
  double tie_tolerance = 0.5;
  /// Longest push chain followed before the push is treated as blocked.
  int max_chain = 16;
  /// Rounds of flee inheritance (a fleeing agent makes the agent in its way
  /// flee too).
  int inherit_rounds = 4;
  /// Also stop a following agent (beyond flee_radius) whose next position
  /// would overlap another agent's: a last-moment safety stop on top of the
  /// planner's dynamic-obstacle avoidance.
  bool guard_followers = true;
  /// Standoff: two active agents (followers beyond the King's flee radius,
  /// or the King and an agent holding inside its stop zone; e.g. face to
  /// face in a doorway, each stopped by the other) whose centres are closer
  /// than standoff_radius and that have both moved slower than stall_speed
  /// for standoff_s seconds. One yields (never the King; else the lower
  /// priority) as it would to the King: it flees out of the other's path
  /// and to standoff_radius, then holds, until the other is farther than
  /// 2 * standoff_radius or standoff_max_s has passed. standoff_s = 0
  /// switches this off.
  double standoff_radius = 2.0;
  double standoff_s = 2.0;
  double stall_speed = 0.05;
  double standoff_max_s = 15.0;
  PriorityWeights weights;
  /// Seed of the tie-breaking draw.
  std::uint64_t seed = 1;

  /// Empty if valid, else an error naming the first bad field and what was
  /// expected.
  core::Result<void> validate() const;
};

}  // namespace pecman::coord
