// Conversions for our own pecman_msgs messages (see header.hpp for the
// conventions). Plain forms: core::TrackedObstacle, msg::RobotCommand
// (core::CoordCommand + robot name), msg::Heartbeat, msg::EstopState,
// msg::MapDelta (fleet_messages.hpp).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "shared/core/fleet_types.hpp"
#include "shared/msg/fleet_messages.hpp"
#include "shared/msg/header.hpp"
#include "shared/msg/sample.hpp"

namespace pecman::msg {

/// Errors: more than limits.max_obstacles; a position beyond
/// limits.max_abs_coordinate, a velocity beyond limits.max_abs_speed, a radius
/// < 0 or beyond limits.max_abs_coordinate, anything non-finite
/// ("obstacles[2].radius = -1 ..."). z components are ignored.
Result<Stamped<std::vector<core::TrackedObstacle>>> fromDds(const idl::ObstacleArray& m,
                                                            const DecodeLimits& limits = {});
Result<Sample<idl::ObstacleArray>> toObstacleArrayMsg(std::span<const core::TrackedObstacle> obstacles,
                                                      const Header& header);

/// Errors: empty robot name; mode not FOLLOW..HOLD; non-finite/out-of-bound
/// target; max_speed < 0, non-finite or above limits.max_abs_speed; king < -1.
Result<Stamped<RobotCommand>> fromDds(const idl::CoordCommand& m, const DecodeLimits& limits = {});
Result<Sample<idl::CoordCommand>> toCoordCommandMsg(const RobotCommand& command, const Header& header);

/// Errors: empty sender; state not a Heartbeat STATE_* value.
Result<Stamped<Heartbeat>> fromDds(const idl::Heartbeat& m, const DecodeLimits& limits = {});
Result<Sample<idl::Heartbeat>> toHeartbeatMsg(const Heartbeat& heartbeat, const Header& header);

/// Errors: reasons with bits outside estop_reason::kAll (version skew).
Result<Stamped<EstopState>> fromDds(const idl::EstopState& m, const DecodeLimits& limits = {});
Result<Sample<idl::EstopState>> toEstopStateMsg(const EstopState& state, const Header& header);

/// Errors: empty source_robot; more than limits.max_walls walls; a non-finite
/// or out-of-bound endpoint ("walls[4].y2 is nan").
Result<Stamped<MapDelta>> fromDds(const idl::MapDelta& m, const DecodeLimits& limits = {});
Result<Sample<idl::MapDelta>> toMapDeltaMsg(const MapDelta& delta, const Header& header);

}  // namespace pecman::msg
