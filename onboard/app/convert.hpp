// DDS sample -> preallocated slot conversions for the onboard threads, and
// preallocated outgoing samples. Pure (no clock, no I/O).
//
// Incoming: each checks header.frame_id against the expected frame (the
// robot's SLAM frame; a mismatch means the coordinates are not ours), every
// number for finiteness and the counts against the slot capacity, and then
// writes into `out` WITHOUT allocating (out's capacity was reserved at
// start-up; too many elements is an error, not a reallocation). Errors name
// the message and field. On error `out` may be partly written: callers
// only publish a slot after success.
//
// Outgoing: Obstacle/Heartbeat/EstopState samples own Cyclone-allocated
// buffers sized once in the constructor; fill() rewrites them in place.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "onboard/core/estop_supervisor.hpp"
#include "shared/core/fleet_types.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/msg/header.hpp"
#include "shared/msg/sample.hpp"
#include "shared/msg/types.hpp"

namespace pecman::onboard::app {

/// nav_msgs/Path -> map-frame points (x, y of every pose, in order).
core::Result<void> planFromDds(const msg::idl::Path& m, std::string_view frame,
                               std::vector<core::Vec2>& out);
/// sensor_msgs/LaserScan -> core::LaserScan (ranges copied; NaN/inf = no return).
core::Result<void> scanFromDds(const msg::idl::LaserScan& m, std::string_view frame,
                               core::LaserScan& out);
/// PoseStamped -> Pose2 in `frame`.
core::Result<core::Pose2> poseFromDds(const msg::idl::PoseStamped& m, std::string_view frame);
/// CoordCommand addressed to `robot` (an empty robot field is accepted as
/// "to whoever listens"; another robot's name is an error); target in `frame`.
core::Result<core::CoordCommand> coordFromDds(const msg::idl::CoordCommand& m, std::string_view robot,
                                              std::string_view frame);

/// CLOCK_REALTIME now as a ROS stamp (header stamps; contract: realtime).
msg::RosTime realtimeStamp();

class ObstacleMsg {
 public:
  ObstacleMsg(std::uint32_t capacity, std::string_view frame);
  /// Rewrites the sample; obstacles beyond the capacity are dropped.
  const msg::idl::ObstacleArray& fill(std::span<const core::TrackedObstacle> obs, msg::RosTime stamp);

 private:
  msg::Sample<msg::idl::ObstacleArray> s_;
  std::uint32_t capacity_;
};

class HeartbeatMsg {
 public:
  explicit HeartbeatMsg(std::string_view sender);
  const msg::idl::Heartbeat& fill(std::uint64_t seq, std::uint8_t state, msg::RosTime stamp);

 private:
  msg::Sample<msg::idl::Heartbeat> s_;
};

class EstopStateMsg {
 public:
  static constexpr std::size_t kTextCapacity = 200;
  explicit EstopStateMsg(std::string_view frame);
  const msg::idl::EstopState& fill(const EStopState& st, msg::RosTime stamp);

 private:
  msg::Sample<msg::idl::EstopState> s_;
};

}  // namespace pecman::onboard::app
