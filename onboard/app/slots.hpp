// The values handed between the onboard threads (all preallocated before
// the control loop starts; see app.hpp for who writes and reads each).
// Times `t` are receive times on CLOCK_MONOTONIC [s] (can_driver::
// monotonicSeconds()), the clock of the control loop and the CAN receive
// thread. Map-frame values are in the robot's SLAM frame (frames.map).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "onboard/core/control_core.hpp"
#include "shared/core/fleet_types.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::onboard::app {

struct PlanSlot {
  double t = kNever;
  std::vector<core::Vec2> points;  ///< capacity follower.path_capacity, reserved once
};

struct PoseSlot {
  double t = kNever;
  core::Pose2 pose;  ///< base frame in the map frame
};

struct CoordSlot {
  double t = kNever;
  core::CoordCommand cmd;
};

struct ScanSlot {
  double t = kNever;
  core::LaserScan scan;  ///< ranges capacity perception.max_scan_ranges
};

struct ObstacleSlot {
  double t = kNever;  ///< receive time of the scan they came from
  std::vector<core::TrackedObstacle> obstacles;  ///< capacity perception.max_tracks
};

/// /<robot>/estop sample: true = external e-stop, false = release + reset request.
struct ExternalEvent {
  double t = 0.0;
  bool active = false;
};

/// Outcome of the last reset request (control loop -> DDS thread, for logs).
enum class ResetResult : std::uint8_t { kNone, kPending, kDone, kNotLatched, kExpired };
const char* toString(ResetResult r);

/// What the control loop publishes after every tick (latest wins).
struct StatusSnapshot {
  std::uint64_t ticks = 0;
  double t = kNever;
  EStopState estop;
  FollowStatus follow = FollowStatus::kNoPath;
  core::Twist2 cmd;
  WheelSpeeds wheels;
  bool motor_running = false;
  std::uint32_t motor_fault_code = 0;
  ResetResult reset = ResetResult::kNone;
  std::uint32_t reset_blocking = 0;  ///< reasons that kept the last request from acting
  std::uint32_t reset_requests = 0;  ///< requests seen so far
  double last_estop_latency = -1.0;  ///< [s] trigger -> zero frames sent, last e-stop (-1: none)
  std::uint64_t overruns = 0;        ///< ticks skipped because the loop was late
  std::uint64_t can_tx_errors = 0;   ///< sends that failed (bus down, queue full, error)
  std::uint64_t event_steps = 0;     ///< out-of-tick steps taken for an e-stop
  std::uint64_t can_estop_malformed = 0;  ///< malformed EStop frames (treated as assert)
  can::CanFrame last_malformed_estop{};   ///< the last of them (for the log)
};

}  // namespace pecman::onboard::app
