// The stop zone: a rectangle in front of the robot that must stay empty.
//
// Robot (base) frame: x forward, y left. The zone spans
// x in [front, front + length + |v| * time_headway], |y| <= width / 2, so it
// grows with the commanded speed. While the robot drives forward, a tracked
// obstacle also counts where its estimated velocity takes it within
// `predict_time` (a pedestrian crossing ahead stops the robot before it is in
// the rectangle, not once it is too close to stop short of it). Both checks
// are pure and allocation-free;
// the scan check is O(number of beams) and is meant to run once per scan
// (10-20 Hz), the result being fed to the supervisor as a flag.
#pragma once

#include <cstdint>
#include <span>

#include "shared/core/fleet_types.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::onboard {

struct StopZoneParams {
  double front = 0.20;          ///< [m] robot front edge ahead of the base origin
  double length = 0.25;         ///< [m] zone depth beyond the front at standstill
  double width = 0.50;          ///< [m] robot width plus margins
  double time_headway = 0.5;    ///< [s] extra depth per m/s of forward speed
  double predict_time = 0.6;    ///< [s] tracked obstacles also checked this far ahead along their velocity
  std::uint32_t min_points = 3; ///< scan points needed to trigger (rejects single-beam noise)
  core::Result<void> validate() const;
};

/// Depth [m] of the zone ahead of the base origin at forward speed v.
double stopZoneReach(const StopZoneParams& p, double v);

/// Number of valid scan returns inside the zone. sensor: the LiDAR pose in
/// the base frame. Returns outside [range_min, range_max] or non-finite are
/// ignored. Only forward speed (v > 0) extends the zone.
std::uint32_t scanPointsInStopZone(const core::LaserScan& scan, const core::Pose2& sensor,
                                   double v, const StopZoneParams& p);

/// True if a tracked obstacle (map frame; its disc) overlaps the zone of a
/// robot at `robot` (map frame) moving at v, now or (v > 0) at its position
/// predicted up to predict_time ahead.
bool obstacleInStopZone(std::span<const core::TrackedObstacle> obstacles, const core::Pose2& robot,
                        double v, const StopZoneParams& p);

/// What is in the zone, for the zone-stop motion rule.
struct ZoneOccupancy {
  bool occupied = false;  ///< a disc overlaps the zone
  bool behind = false;    ///< one of those discs has its centre at x < 0 (base frame)
};
ZoneOccupancy obstacleZoneOccupancy(std::span<const core::TrackedObstacle> obstacles,
                                    const core::Pose2& robot, double v, const StopZoneParams& p);

/// The zone-stop motion rule: may a robot whose zone is occupied execute
/// cmd? Allowed is motion along which the distance from the base origin to
/// every intruder does not shrink. A point q (base frame) moves at
/// d|q|/dt = -v q.x / |q| under any (v, w): rotation never changes it, so
/// rotation in place always passes; forward motion (v > 0) never passes
/// (everything in the zone lies ahead); reversing passes unless an
/// intruding obstacle has its centre behind the base (obstacle_behind).
/// Non-finite commands do not pass. Distance is measured from the base
/// origin: for a non-circular footprint a rotation may swing a corner
/// closer (docs/ONBOARD.md "Stop zone").
bool zoneStopAllows(const core::Twist2& cmd, bool obstacle_behind);

}  // namespace pecman::onboard
