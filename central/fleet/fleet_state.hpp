// FleetState: what the threads share about each robot, besides the map
// deltas (those go through the lock-free DeltaLog).
//
// Design: one small mutex per robot slot, held only to copy a few values in
// or out (no work, no allocation beyond vector copies, never while calling
// DDS or the planner). Writers: the DDS receive thread (pose, obstacles,
// goal requests), the robot's planner thread (path), the coordinator thread
// (coordination command). Readers: everyone, via snapshot(). Everything is
// in the shared planning frame; times are steady-clock seconds.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "shared/core/fleet_types.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"

namespace pecman::fleet {

/// Liveness of a robot from its pose stream.
enum class Liveness : std::uint8_t {
  kNoPose,  ///< no pose received yet: not planned for, not an obstacle
  kAlive,   ///< poses arrive
  kLost,    ///< no pose for timeouts.pose_lost_s: plan not published
};
const char* toString(Liveness l);

/// Pure: the liveness at `now` of a robot whose last pose arrived at
/// `last_pose` (nullopt: never). Lost when now - last_pose > timeout.
Liveness livenessAt(std::optional<double> last_pose, double now, double timeout);

struct RobotSnapshot {
  std::optional<double> pose_time;     ///< steady [s] of the last pose, nullopt: none yet
  core::Pose2 pose;                    ///< last pose (shared frame)
  core::Vec2 vel{0.0, 0.0};            ///< estimated from successive poses [m/s]
  std::vector<core::TrackedObstacle> obstacles;  ///< onboard clustering (shared frame)
  std::optional<core::Vec2> goal;      ///< requested goal (shared frame)
  std::uint64_t goal_version = 0;      ///< +1 per goal request
  std::vector<core::Vec2> path;        ///< the planner's path (shared frame), robot first
  std::optional<core::Vec2> planned_goal;  ///< the goal the planner accepted (a rejected request leaves it)
  bool at_goal = false;
  core::CoordCommand coord;            ///< latest coordination command
  bool coord_valid = false;
};

class FleetState {
 public:
  explicit FleetState(std::size_t robots);

  std::size_t size() const { return slots_.size(); }
  /// A copy of robot i's state (any thread).
  RobotSnapshot snapshot(std::size_t i) const;
  /// Pose, velocity and liveness inputs only (cheaper: no vectors).
  RobotSnapshot poseSnapshot(std::size_t i) const;

  /// DDS thread: a new pose (velocity estimated from the previous one).
  void setPose(std::size_t i, const core::Pose2& pose, double now);
  void setObstacles(std::size_t i, std::vector<core::TrackedObstacle> obstacles);
  /// DDS thread or start-up: a new goal request (bumps goal_version).
  void requestGoal(std::size_t i, const core::Vec2& goal);
  /// Planner thread.
  void setPath(std::size_t i, const std::vector<core::Vec2>& path, bool at_goal,
               std::optional<core::Vec2> planned_goal);
  /// Coordinator thread.
  void setCoord(std::size_t i, const core::CoordCommand& cmd);

 private:
  struct Slot {
    mutable std::mutex mu;
    RobotSnapshot s;
  };
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace pecman::fleet
