// PathFollower: regulated pure pursuit (after Nav2's Regulated Pure Pursuit)
// honouring the corridor-coordination command.
//
//  * lookahead = clamp(|v| * lookahead_time, min_lookahead, max_lookahead)
//    (velocity-scaled), carrot = the path point that far along the path
//    (arc length) from the robot's closest point;
//  * curvature k = 2 y / (x^2 + y^2) of the carrot in the robot frame;
//  * speed regulation: v *= r / regulated_min_radius when the turning radius
//    r = 1/|k| is tighter (not below regulated_min_speed), and
//    v *= d / approach_distance within approach_distance of the goal (not
//    below min_approach_speed); then w = v k, with v reduced so |w| <= max_w;
//  * rotate in place while the carrot is more than rotate_min_angle off the
//    heading;
//  * goal reached when the robot is within goal_tolerance of the last point
//    (latched until the next setPath).
//
// Clearance (setGuard, clearance_guard.hpp): with a guard whose scan is
// fresh, the carrot is pulled in along the path until the chord to it keeps
// the body clear of every scan point, and a commanded arc that would touch
// one loses its translation. Without a guard (or a fresh scan) the
// follower is exactly the one above.
//
// CoordCommand: kFollow and kKing follow the path; kFlee and kPushed drive
// straight to `target` (kPushed may reverse up to max_reverse_distance when
// the target is behind); kHold outputs zero. max_speed > 0 caps the speed.
//
// Memory: path buffers are allocated once in the constructor (capacity
// path_capacity); setPath and step never allocate. step is O(window):
// the closest-point search starts at the previous progress index and stops
// after search_distance metres of path once the distance stops falling (it
// scans the rest of the path only
// when nothing in the window is within max_lookahead: a pose jump). Progress
// never moves backwards along the path. Frames: everything in the map frame.
// Single-threaded.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "onboard/core/clearance_guard.hpp"
#include "shared/core/fleet_types.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"

namespace pecman::onboard {

struct FollowerParams {
  double desired_speed = 0.5;        ///< [m/s]
  double lookahead_time = 1.5;       ///< [s]
  double min_lookahead = 0.3;        ///< [m]
  double max_lookahead = 0.9;        ///< [m]
  double regulated_min_radius = 0.9; ///< [m] curvature regulation starts below this radius
  double regulated_min_speed = 0.1;  ///< [m/s] floor of curvature regulation
  double approach_distance = 0.8;    ///< [m] slow-down distance before the goal
  double min_approach_speed = 0.05;  ///< [m/s]
  double goal_tolerance = 0.10;      ///< [m]
  double max_w = 1.5;                ///< [rad/s]
  double rotate_min_angle = 0.785;   ///< [rad] rotate in place above this carrot angle
  double rotate_speed = 1.0;         ///< [rad/s]
  double max_reverse_distance = 1.0; ///< [m] kPushed: reverse to targets behind, up to this far
  double search_distance = 3.0;      ///< [m] closest-point search window along the path
  std::uint32_t path_capacity = 4096;
  core::Result<void> validate() const;
};

enum class FollowStatus : std::uint8_t {
  kNoPath,       ///< no (valid) path: zero command
  kFollowing,
  kRotating,     ///< turning in place towards the carrot
  kGoalReached,  ///< zero command
  kHolding,      ///< CoordMode::kHold: zero command
};
const char* toString(FollowStatus s);

struct FollowOutput {
  core::Twist2 cmd;                ///< unlimited command; the limiter smooths it
  FollowStatus status = FollowStatus::kNoPath;
  core::Vec2 carrot{0.0, 0.0};     ///< [m] map frame
  double curvature = 0.0;          ///< [1/m]
  double distance_to_goal = 0.0;   ///< [m] remaining along the path (straight line for flee/push)
};

class PathFollower {
 public:
  explicit PathFollower(const FollowerParams& p);

  /// Replaces the path (map frame). Consecutive duplicate points are
  /// dropped. Errors (the path is then cleared, the robot stops): a
  /// non-finite point, or more points than path_capacity. An empty span
  /// clears the path.
  core::Result<void> setPath(std::span<const core::Vec2> points);
  void clearPath();
  std::size_t pathSize() const { return size_; }

  /// The guard consulted by step() (nullptr: none). The caller prepares it
  /// for the current time and pose before each step (ControlCore does).
  void setGuard(const ClearanceGuard* guard) { guard_ = guard; }

  /// One control step. current_v: the currently commanded linear speed
  /// [m/s] (scales the lookahead). Non-finite pose gives kNoPath / zero.
  FollowOutput step(const core::Pose2& pose, double current_v, const core::CoordCommand& cmd);

  const FollowerParams& params() const { return p_; }

 private:
  FollowOutput followPath(const core::Pose2& pose, double lookahead, double speed_cap);
  FollowOutput driveTo(const core::Pose2& pose, const core::Vec2& target, double lookahead,
                       double speed_cap, bool may_reverse);
  FollowOutput pursue(const core::Pose2& pose, const core::Vec2& carrot, double remaining,
                      double speed_cap, bool reverse) const;
  double clearCarrot(const core::Vec2& pos, double s_closest, double lookahead) const;
  double pathClearance(double from, double to) const;
  void keepArcClear(const core::Pose2& pose, FollowOutput& out) const;
  std::size_t closestSegment(const core::Vec2& p) const;
  core::Vec2 pointAt(double s) const;

  FollowerParams p_;
  std::vector<core::Vec2> pts_;   // capacity p_.path_capacity, size never changes
  std::vector<double> arc_;       // cumulative arc length at each point
  std::size_t size_ = 0;
  std::size_t progress_ = 0;      // segment index of the last closest point
  bool goal_reached_ = false;
  const ClearanceGuard* guard_ = nullptr;
};

}  // namespace pecman::onboard
