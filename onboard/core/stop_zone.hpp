// The stop zone: a rectangle in front of the robot that must stay empty.
//
// Robot (base) frame: x forward, y left. The zone spans
// x in [front, front + length + |v| * time_headway], |y| <= width / 2, so it
// grows with the commanded speed. Both checks are pure and allocation-free;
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
/// robot at `robot` (map frame) moving at v.
bool obstacleInStopZone(std::span<const core::TrackedObstacle> obstacles, const core::Pose2& robot,
                        double v, const StopZoneParams& p);

}  // namespace pecman::onboard
