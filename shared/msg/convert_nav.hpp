// Conversions for nav_msgs/OccupancyGrid, geometry_msgs/PoseStamped,
// nav_msgs/Path, geometry_msgs/Twist and std_msgs/Bool (see header.hpp for the
// shared conventions: pure, Result errors naming the field, stamps passed in).
#pragma once

#include <span>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/msg/header.hpp"
#include "shared/msg/sample.hpp"

namespace pecman::msg {

/// Validates and copies a grid. Errors: header; resolution non-finite or
/// outside [limits.min_resolution, limits.max_resolution]; width*height
/// (computed in 64 bits) above limits.max_grid_cells; data length !=
/// width*height; origin non-finite/not normalisable; a cell outside -1..100.
/// The origin's roll/pitch are dropped (planar map).
Result<Stamped<core::OccupancyGrid>> fromDds(const idl::OccupancyGrid& m, const DecodeLimits& limits = {});
/// info.map_load_time = header.stamp. Error if data.size() != width*height,
/// the resolution is not finite and > 0, or the origin is not finite.
Result<Sample<idl::OccupancyGrid>> toOccupancyGridMsg(const core::OccupancyGrid& grid, const Header& header);

/// PoseStamped -> Pose2 (z and roll/pitch dropped).
Result<Stamped<core::Pose2>> fromDds(const idl::PoseStamped& m, const DecodeLimits& limits = {});
Result<Sample<idl::PoseStamped>> toPoseStampedMsg(const core::Pose2& pose, const Header& header);

/// nav_msgs/Path -> points (x, y of each pose; the frame is header.frame_id).
/// Per-pose headers and orientations are ignored (nav2 fills them loosely).
/// Errors: more than limits.max_path_poses poses, a non-finite or out-of-bound
/// position ("poses[3].pose.position.x").
Result<Stamped<std::vector<core::Vec2>>> fromDds(const idl::Path& m, const DecodeLimits& limits = {});
/// Every pose gets `header` (frame and stamp, as nav2 does) and an orientation
/// along the path (towards the next point; the last point keeps the previous
/// heading; a single point gets yaw 0). Error for a non-finite point.
Result<Sample<idl::Path>> toPathMsg(std::span<const core::Vec2> points, const Header& header);

/// Twist -> Twist2 {v = linear.x, w = angular.z}; the other components are
/// ignored but must be finite. Errors: non-finite, |v| or |w| above
/// limits.max_abs_speed.
Result<core::Twist2> fromDds(const idl::Twist& m, const DecodeLimits& limits = {});
Result<Sample<idl::Twist>> toTwistMsg(const core::Twist2& twist);

/// std_msgs/Bool (any non-zero byte reads as true; cannot fail).
bool fromDds(const idl::Bool& m);
Sample<idl::Bool> toBoolMsg(bool value);

}  // namespace pecman::msg
