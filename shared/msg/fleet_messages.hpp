// Plain (DDS-free) forms of the pecman_msgs messages that have no shared/core
// type yet. Header-only, no Cyclone includes, so pure cores may use them.
// The wire forms are in shared/msg/idl/pecman_msgs.idl; convert_fleet.hpp
// converts between the two.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shared/core/fleet_types.hpp"
#include "shared/core/geometry.hpp"

namespace pecman::msg {

/// Heartbeat.state (pecman_msgs/Heartbeat STATE_*).
enum class HeartbeatState : std::uint8_t { kOk = 0, kDegraded = 1, kEstop = 2, kShuttingDown = 3 };

/// Liveness message of "central" or one robot; seq increases by 1 per beat.
struct Heartbeat {
  std::string sender;
  std::uint64_t seq = 0;
  HeartbeatState state = HeartbeatState::kOk;
};

/// Bits of EstopState.reasons (pecman_msgs/EstopState REASON_*); the same
/// values as pecman::onboard::EStopReason (tests/unit/msg checks it).
namespace estop_reason {
inline constexpr std::uint32_t kPlanStale = 1u;         ///< no plan within plan_timeout (only while following; a stop)
inline constexpr std::uint32_t kCentralLost = 2u;       ///< central heartbeat late (stop) or older than central_grace (latched)
inline constexpr std::uint32_t kPoseStale = 4u;         ///< no pose within pose_timeout
inline constexpr std::uint32_t kObstacleInZone = 8u;    ///< a tracked obstacle inside the stop zone
inline constexpr std::uint32_t kScanInZone = 16u;       ///< scan points inside the stop zone
inline constexpr std::uint32_t kMotorLost = 32u;        ///< controller heartbeat late (stop) or older than motor_grace (latched)
inline constexpr std::uint32_t kMotorFault = 64u;       ///< motor controller reports a fault
inline constexpr std::uint32_t kBusDown = 128u;         ///< CAN interface down or unusable
inline constexpr std::uint32_t kBusOff = 256u;          ///< CAN controller bus-off
inline constexpr std::uint32_t kExternal = 512u;        ///< external e-stop (topic, button, CAN EStop frame)
inline constexpr std::uint32_t kAll = 1023u;            ///< every defined bit
}  // namespace estop_reason

/// Latched e-stop state of one robot.
struct EstopState {
  bool active = false;
  std::uint32_t reasons = 0;  ///< estop_reason bits; other bits are rejected
  std::string reason;         ///< human-readable detail
};

/// Walls newly found in one robot's map, in the shared map frame [m].
struct MapDelta {
  std::string source_robot;
  std::uint64_t seq = 0;
  std::vector<core::Segment> walls;
};

/// A coordination command addressed to one robot by name.
struct RobotCommand {
  std::string robot;
  core::CoordCommand command;
};

}  // namespace pecman::msg
