// RobotPlanner: one robot's planning cycle (the body of its planner thread),
// pure: no threads, no DDS, time and inputs passed in. The bench and the
// tests run it directly; the server calls it from a planner thread.
//
// Per cycle:
//   1. drain this robot's DeltaLog cursor (independent mode: only deltas
//      whose source is this robot) and hand the new walls to the planner
//      (Planner::onWalls; before a goal exists they are kept in the map the
//      planner will start from). After an eviction (this planner fell more
//      than half the log's capacity behind) the read starts with a snapshot
//      of the trimmed walls: only the walls the planner does not know yet
//      (mapping::diffWalls against its map) are handed on, nothing is lost;
//   2. with a pose: Planner::onObstacles(obstacles, pose, speed), which
//      morphs the tree (SMART) and refreshes the path.
// Goals: setGoal() validates with Planner::goalError against the walls known
// now (outside the bounds, inside a wall -> error, the old goal stays) and
// builds a new tree (a new goal rebuilds that robot's tree).
// Thread safety: none (one thread owns it); it only reads the DeltaLog (own cursor).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "central/fleet/config.hpp"
#include "central/fleet/delta_log.hpp"
#include "central/planner/planner.hpp"
#include "shared/core/fleet_types.hpp"
#include "shared/core/rng.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::fleet {

struct CycleInput {
  std::optional<core::Vec2> robot;            ///< shared frame; nullopt: no usable pose (skip planning)
  double speed = 0.0;                         ///< [m/s]
  std::span<const planner::Obstacle> obstacles;
};

struct CycleReport {
  std::size_t deltas = 0;        ///< deltas read this cycle (own or applied)
  std::size_t walls = 0;         ///< walls handed to the planner
  bool resynced = false;         ///< the read started from a snapshot after an eviction
  bool planned = false;          ///< onObstacles ran
  bool has_path = false;
  bool path_changed = false;     ///< the path differs from the previous cycle's
  bool rebuild = false;          ///< a full rebuild happened (walls or obstacles)
  double micros = 0.0;           ///< the whole cycle
};

class RobotPlanner {
 public:
  /// `log` must outlive this; the cursor starts at the log's beginning.
  RobotPlanner(const FleetConfig& config, int robot, DeltaLog& log, std::uint64_t seed,
               const core::Clock* clock = nullptr);

  /// Validates and adopts a goal (shared frame), rebuilding the tree.
  core::Result<void> setGoal(const core::Vec2& goal);
  std::optional<core::Vec2> goal() const { return goal_; }

  CycleReport cycle(const CycleInput& in);

  /// The current path (shared frame, robot first), empty if none / no goal.
  const std::vector<core::Vec2>& path() const { return path_; }
  bool atGoal(const core::Vec2& robot) const;
  /// Walls this robot's planner knows (planner map, or the pending map before a goal).
  const core::WallMap& knownWalls() const { return planner_ ? planner_->map() : pending_; }
  const planner::Planner* planner() const { return planner_.get(); }
  int robot() const { return robot_; }
  std::uint64_t deltasRead() const { return cursor_.position(); }

  /// Up to `max_edges` tree edges (every k-th live node's edge to its parent)
  /// for RViz.
  void treeEdges(std::size_t max_edges, std::vector<core::Segment>& out) const;

 private:
  /// Appends the new walls to `walls`; the read's report.
  DeltaLog::ReadReport drainDeltas(std::vector<core::Segment>& walls);

  const FleetConfig& config_;
  int robot_;
  DeltaLog::Cursor cursor_;
  core::Rng rng_;
  const core::Clock* clock_;
  core::WallMap pending_;                 // walls before the first goal
  std::unique_ptr<planner::Planner> planner_;
  std::optional<core::Vec2> goal_;
  std::optional<core::Vec2> last_robot_;
  std::vector<core::Vec2> path_;
  std::vector<core::Segment> walls_scratch_;
};

/// What other robots mean to robot `self`'s planner this cycle (pure).
struct PeerView {
  bool known = false;       ///< a pose was ever received
  bool alive = false;       ///< fresh pose
  double lost_for = 0.0;    ///< [s] since it was lost (when !alive)
  core::Vec2 pos{0.0, 0.0};
  core::Vec2 vel{0.0, 0.0};
};

/// Obstacles for robot `self`: other robots (unless `self_is_king`: the
/// King's planner ignores them, PECMAN Phase 4), each at its pose with its
/// velocity and radius `robot_radius`; a lost robot for lost_obstacle_s at its
/// last pose, standing still, then not at all; and the robot's own tracked
/// obstacles (onboard clustering, shared frame), except tracks within
/// robot_radius + 0.3 m of a live peer (that peer seen by the LiDAR: peers
/// are known from their own poses, not inferred from scans, as in the paper).
void buildObstacles(int self, bool self_is_king, std::span<const PeerView> peers,
                    std::span<const core::TrackedObstacle> tracked, const FleetConfig& config,
                    std::vector<planner::Obstacle>& out);

}  // namespace pecman::fleet
