// ControlCore: one tick of the onboard control loop, as a pure object.
//
//   pose -> PathFollower -> EStopSupervisor -> VelocityLimiter -> toWheels
//        -> MotorLink -> CAN frames
//
// The onboard app owns one ControlCore in its control-loop thread (default
// 50 Hz). All on*() inputs and step() must be called from that thread
// (other threads hand data over through queues, e.g. SpscRing for CAN
// frames). After construction nothing allocates: the path buffer and the
// frame buffer have fixed capacities (onPlan rejects longer paths). Time t
// [s] is passed in (any monotonic clock, the same for all calls).
//
// E-stop: when the supervisor is active the limiter is bypassed (stopNow)
// and the frames of this very tick command zero velocity (for the native
// profile the highest-priority EStop frame comes first). External e-stops
// (setExternalEStop, native EStop frames from other nodes) are edge-latched
// (ExternalEStop): an assert is seen by the next step() whatever follows it.
//
// Controlled stop (supervisor "stopping", central heartbeat late): no EStop
// frame, no latch; the command is the one of the tick before the stop began,
// scaled by the supervisor's link_scale (1 -> 0 over central_stop_ramp,
// along the same arc), and the limiter is kept at that value so driving
// resumes smoothly when the heartbeat returns.
//
// Halt (supervisor "stopping", no fresh plan or motor-controller heartbeat
// late): zero at once (limiter stopNow), no latch; for a late motor
// controller the controllers also get an EStop frame, released when its
// heartbeats return. Driving resumes by itself when the plan or heartbeat is
// fresh again.
//
// Zone stop (supervisor "stopping", obstacle/scan in the stop zone): no
// EStop frame, no latch; the limited command passes only if
// zoneStopAllows() it (turning in place, reversing away), otherwise the
// command is zero at once (limiter stopNow). FLEE/HOLD/push commands from
// the coordination layer therefore still act; the stop ends when the zone
// is clear. While it lasts the zone keeps the depth it had at the speed
// when the stop began (otherwise the zone would shrink as the robot stops,
// clear, and the robot would creep forward stop by stop).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "onboard/core/clearance_guard.hpp"
#include "onboard/core/estop_supervisor.hpp"
#include "onboard/core/external_estop.hpp"
#include "onboard/core/motor_link.hpp"
#include "onboard/core/path_follower.hpp"
#include "onboard/core/stop_zone.hpp"
#include "onboard/core/velocity_limiter.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::onboard {

struct ControlParams {
  double rate_hz = 50.0;
  FollowerParams follower;
  ClearanceParams clearance;  ///< the follower's scan-based clearance guard
  SupervisorParams supervisor;
  LimiterParams limiter;
  DiffDriveParams drive;
  StopZoneParams stop_zone;
  MotorLinkParams motor;
  core::Pose2 lidar_mount;  ///< LiDAR pose in the base frame
  /// Validates every part; the message names the failing field.
  core::Result<void> validate() const;
};

struct TickOutput {
  std::span<const can::CanFrame> frames;  ///< valid until the next step()/requestReset()
  EStopState estop;
  FollowOutput follow;
  core::Twist2 cmd;     ///< after limits (what the wheels get)
  WheelSpeeds wheels;   ///< [rad/s]
};

class ControlCore {
 public:
  static constexpr std::size_t kMaxFrames = 2 * MotorLink::kMaxFrames;

  explicit ControlCore(const ControlParams& p);
  ControlCore(const ControlCore&) = delete;  // the follower points at guard_
  ControlCore& operator=(const ControlCore&) = delete;

  core::Result<void> onPlan(double t, std::span<const core::Vec2> path);
  void onPose(double t, const core::Pose2& pose);
  void onCentralHeartbeat(double t);
  void onCoord(double t, const core::CoordCommand& cmd);
  /// Computes the stop-zone flag for this scan and hands its points (map
  /// frame, at the latest pose) to the clearance guard (O(beams)).
  void onScan(double t, const core::LaserScan& scan);
  /// Computes the obstacle flag with the latest pose (O(obstacles)).
  void onObstacles(double t, std::span<const core::TrackedObstacle> obstacles);
  /// t: the frame's receive time. Native profile: EStop frames (id 0x001)
  /// go to the external e-stop input (malformed ones assert, see
  /// ExternalEStop); everything else to the MotorLink.
  void onCanFrame(double t, const can::CanFrame& f);
  /// From the CAN driver: interface down (ENETDOWN) / controller bus-off.
  void setBusState(bool down, bool bus_off);
  /// The /<robot>/estop topic (or the loop's own shutdown assert), received at t.
  void setExternalEStop(double t, bool active);
  const ExternalEStop& external() const { return external_; }

  /// Operator reset: clears the latch if nothing is wrong now; returns the
  /// blocking reasons (0 = cleared). The release/clear-fault frames go out
  /// with the next step().
  std::uint32_t requestReset(double t);

  const TickOutput& step(double t);
  const TickOutput& last() const { return out_; }
  const MotorFeedback& motor() const { return link_.feedback(); }

  /// What the supervisor would see in a step at t (for event-driven callers:
  /// an input that arrives between ticks can ask whether it trips the
  /// e-stop and step at once). O(1), no allocation, changes nothing.
  SupervisorInputs supervisorInputs() const { return inputs(); }
  std::uint32_t pendingReasons(double t) const { return supervisor_.evaluate(t, inputs()); }
  /// True if a step at t (between ticks) would stop harder than the last
  /// one: a latching reason while not active, a new non-latching stop
  /// reason, or the central link scale reaching 0 while moving. O(1).
  bool wantsEventStep(double t) const;
  /// Earliest time after which a source that is fresh now goes stale (plan,
  /// central heartbeat - its stop start, zero point and grace -, pose, motor
  /// heartbeat; +inf if none is fresh). A caller that wakes just after it
  /// sees the timeout at once instead of up to one period later.
  double nextDeadline(double t) const;

 private:
  SupervisorInputs inputs() const;
  core::Twist2 command(const core::Twist2& prev, double dt);
  double zoneSpeed() const;  // speed that sets the zone depth

  ControlParams p_;
  ClearanceGuard guard_;
  PathFollower follower_;
  EStopSupervisor supervisor_;
  VelocityLimiter limiter_;
  MotorLink link_;
  core::Pose2 pose_;
  core::CoordCommand coord_;
  SupervisorInputs in_;
  double last_step_t_ = kNever;
  core::Twist2 ramp_from_;   // command when the controlled stop began
  bool ramping_ = false;
  bool scan_in_zone_ = false;
  bool obstacle_in_zone_ = false;
  bool obstacle_behind_ = false;  // an intruding obstacle's centre is behind the base
  // Zone stop: the speed whose zone depth is kept until the zone is clear (0: none).
  static constexpr double kZoneHoldMin = 1e-9;
  double zone_hold_v_ = 0.0;
  ExternalEStop external_;
  std::size_t pending_ = 0;  // reset frames waiting for the next step
  std::array<can::CanFrame, kMaxFrames> frames_{};
  TickOutput out_;
};

}  // namespace pecman::onboard
