// ClearanceGuard: keeps the follower's commanded motion clear of what the
// live LiDAR scan sees (walls, door posts, robots, pedestrians), after Nav2's
// Regulated Pure Pursuit collision checking, but with the carrot re-targeted
// instead of only stopping.
//
// Why: pure pursuit steers at a carrot up to max_lookahead ahead along the
// path; around a door post the chord to the carrot cuts the inside of the
// corner by up to a few decimetres, so a plan that keeps clearance can still
// drive the body into the post (issue 21: 26 refused moves with the planner's
// clearance equal to the robot radius).
//
// The rules, per control step (PathFollower asks; scan points are in the map
// frame, taken at the pose the robot had when the scan arrived):
//  * need = min(body_radius + margin, d_now), d_now the distance of the
//    nearest scan point to the robot now: the robot never has to be clearer
//    than it already is, so a robot that is close to a wall can still move;
//  * the carrot is the farthest of the candidates at lookahead, 0.7 x,
//    0.7^2 x, ... (down to min_lookahead / 4) whose straight chord from the
//    robot keeps every point at >= min(need, the plan's own clearance over
//    the same stretch): the chord may not cut closer than the plan goes; a
//    shortened carrot caps the speed at desired x chosen/lookahead
//    (not below regulated_min_speed);
//  * last, the commanded arc over `horizon` seconds is checked the same way
//    (its chord): if it would come closer than min(body_radius, d_now) the
//    translation is zeroed (turning in place stays allowed).
// Scans older than max_scan_age are ignored (the supervisor's stop zone and
// staleness rules stay the backstop); with no fresh scan the guard passes
// everything, exactly as before it existed.
//
// Memory: the point buffers are allocated once (max_points); scans with more
// valid returns are decimated uniformly. setScan is O(beams), prepare O(points),
// clearance O(near points). No allocation after construction. Single-threaded.
#pragma once

#include <cstdint>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::onboard {

struct ClearanceParams {
  bool enabled = false;          ///< off by default: see docs/ONBOARD.md (measured cost)
  double body_radius = 0.5;      ///< [m] the robot's disc (robot.radius)
  double margin = 0.10;          ///< [m] wanted clearance beyond the body
  double horizon = 0.5;          ///< [s] the commanded arc checked this far ahead
  double max_scan_age = 0.5;     ///< [s] older scans are not used
  std::uint32_t max_points = 2048;
  core::Result<void> validate() const;
};

class ClearanceGuard {
 public:
  explicit ClearanceGuard(const ClearanceParams& p);

  /// A new scan; sensor = the LiDAR pose in the map frame at that time.
  void setScan(double t, const core::LaserScan& scan, const core::Pose2& sensor);
  /// Selects the points within `reach` of `pos` if the scan is fresh at t;
  /// afterwards active() says whether there is anything to keep clear of.
  void prepare(double t, const core::Vec2& pos, double reach);
  bool active() const { return near_n_ > 0; }
  /// Distance from the nearest selected point to the segment a-b (+inf if none).
  double clearance(const core::Vec2& a, const core::Vec2& b) const;
  const ClearanceParams& params() const { return p_; }
  std::size_t points() const { return n_; }

 private:
  ClearanceParams p_;
  std::vector<core::Vec2> pts_;   // map frame, capacity max_points
  std::vector<core::Vec2> near_;  // selected by prepare()
  std::size_t n_ = 0, near_n_ = 0;
  double scan_t_ = -1e300;
};

}  // namespace pecman::onboard
