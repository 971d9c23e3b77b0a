// EStopSupervisor: the onboard safety latch.
//
// Every control tick the caller passes the freshness timestamps and flags of
// all e-stop sources; the supervisor computes the current reasons and
// latches. Once latched, the e-stop stays active until reset() is called
// while no reason is present. step() and reset() are O(1) and never
// allocate (the text is a fixed buffer, rewritten only when the state
// changes). Time t [s] is any monotonic clock, passed in. Single-threaded.
//
// Start-up: until every enabled source has been seen healthy once, the
// output is active with the missing reasons but NOT latched ("waiting for
// inputs"); the first fully healthy tick arms the latch. After that any
// latching reason latches.
//
// What the caller must do on active: command zero velocity in the very next
// CAN frame (MotorLink does this) and bypass smoothing (VelocityLimiter::stopNow).
//
// Controlled, non-latching stops (EStopState::stopping; docs/ONBOARD.md
// "Link loss"): the central heartbeat is graded. Age <= central_timeout -
// central_stop_ramp: fine. Older: a controlled stop; link_scale falls
// linearly from 1 to 0 over central_stop_ramp, so the wheels are commanded
// zero once the age reaches central_timeout. It ends by itself when a fresh
// heartbeat arrives. Only a heartbeat older than central_grace is the
// latching reason kReasonCentralLost. The caller scales its command by
// link_scale while the stop lasts (ControlCore does).
//
// The motor-controller heartbeat is graded the same way: older than
// motor_timeout, a stop (zero at once); older than motor_grace, the latch.
// So is the pose: older than pose_timeout, a stop (zero at once, EStop
// frames to the controllers: the robot does not know where it is); older
// than pose_grace, the latch (a localisation or DDS stall of a loaded host
// must not need a person; a lost localisation still does).
// A stale plan (older than plan_timeout while following) is a stop that
// never latches: central is alive but has not planned (a restarted central
// planning its first trees, a slow planner); the robot waits for the next
// plan, nobody has to reset it.
//
// Stop zone (docs/ONBOARD.md "Stop zone"): an obstacle or scan points in
// the zone are non-latching stops too (kZoneReasons in `stopping`): the
// caller commands zero, except motion that does not approach what is in the
// zone (zoneStopAllows), and the stop ends when the zone is clear. Latched
// e-stops are for faults: central lost beyond central_grace, motor
// controller silent beyond motor_grace, pose stale beyond pose_grace, motor fault, bus
// down/off, external.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <utility>

#include "shared/core/result.hpp"

namespace pecman::onboard {

/// E-stop reasons (bitmask). Values are part of the wire format: the native
/// CAN EStop frame carries the low 16 bits; the DDS state message carries all.
enum EStopReason : std::uint32_t {
  kReasonNone = 0,
  kReasonPlanStale = 1u << 0,        ///< no plan within plan_timeout (only while following; never latches)
  kReasonCentralLost = 1u << 1,      ///< central heartbeat older than central_timeout
  kReasonPoseStale = 1u << 2,        ///< pose older than pose_timeout (stop) / pose_grace (latch)
  kReasonObstacleInZone = 1u << 3,   ///< a tracked obstacle inside the stop zone
  kReasonScanInZone = 1u << 4,       ///< scan points inside the stop zone
  kReasonMotorLost = 1u << 5,        ///< motor-controller heartbeat older than motor_timeout (stop) / motor_grace (latch)
  kReasonMotorFault = 1u << 6,       ///< motor controller reports a fault
  kReasonBusDown = 1u << 7,          ///< CAN interface down (ENETDOWN) or unusable
  kReasonBusOff = 1u << 8,           ///< CAN controller bus-off
  kReasonExternal = 1u << 9,         ///< external e-stop (topic, button, CAN EStop frame)
  kReasonAll = (1u << 10) - 1,
};
/// Short name of the lowest set bit of `reasons` ("none" for 0).
const char* reasonName(std::uint32_t reasons);

/// "Never seen": use as the timestamp of a source that has not reported yet.
inline constexpr double kNever = -std::numeric_limits<double>::infinity();

/// The stop-zone reasons: non-latching stops (see "Stop zone" above).
inline constexpr std::uint32_t kZoneReasons = kReasonObstacleInZone | kReasonScanInZone;
/// Non-latching stops that command zero at once (no ramp, no zone exception).
inline constexpr std::uint32_t kHaltReasons = kReasonPlanStale | kReasonMotorLost | kReasonPoseStale;
/// Reasons that stop the robot without latching (EStopState::stopping).
inline constexpr std::uint32_t kStopReasons =
    kReasonPlanStale | kReasonCentralLost | kReasonMotorLost | kReasonPoseStale | kZoneReasons;

struct SupervisorParams {
  double plan_timeout = 1.0;       ///< [s]
  double central_timeout = 0.150;  ///< [s] heartbeat age at which the wheels are at zero
  double central_stop_ramp = 0.05; ///< [s] controlled stop: ramp to zero over this (0..central_timeout)
  double central_grace = 1.0;      ///< [s] heartbeat age that latches (>= central_timeout)
  double pose_timeout = 0.25;      ///< [s] pose age that stops
  double pose_grace = 2.0;         ///< [s] pose age that latches (>= pose_timeout)
  double motor_timeout = 0.35;     ///< [s] heartbeat age that stops (every 100 ms: 3 lost + jitter)
  double motor_grace = 1.0;        ///< [s] heartbeat age that latches (>= motor_timeout)
  std::uint32_t enabled = kReasonAll;  ///< sources that can trigger (others ignored)
  core::Result<void> validate() const;
};

/// Everything the supervisor looks at in one tick. Timestamps are the times
/// the last message of the source was received (kNever if none).
struct SupervisorInputs {
  double plan_t = kNever;
  double central_t = kNever;
  double pose_t = kNever;
  double motor_t = kNever;
  bool plan_required = true;  ///< false while the robot does not follow a plan (hold/flee/push)
  bool obstacle_in_zone = false;
  bool scan_in_zone = false;
  bool motor_fault = false;
  bool bus_down = false;
  bool bus_off = false;
  bool external = false;
};

/// The published e-stop state (plain struct; the DDS adapter converts it).
struct EStopState {
  bool active = true;               ///< command zero velocity
  bool latched = false;             ///< needs reset() (false while waiting for inputs)
  std::uint32_t reasons = 0;        ///< all reasons seen since the latch (or current while waiting)
  std::uint32_t current = 0;        ///< reasons present in the last tick
  std::uint32_t first_reason = 0;   ///< the single reason that tripped the latch
  double since = kNever;            ///< [s] time of the latch
  std::uint32_t stopping = 0;       ///< non-latching stop reasons now (kStopReasons bits)
  double link_scale = 1.0;          ///< central link: command scale 1..0 (0 = zero now)
  std::array<char, 160> text{};     ///< human-readable, NUL-terminated
};

class EStopSupervisor {
 public:
  explicit EStopSupervisor(const SupervisorParams& p);

  const EStopState& step(double t, const SupervisorInputs& in);
  /// Clears the latch if no reason is present now (computed from `in` at
  /// t); otherwise returns the reasons that block the reset and stays
  /// latched. Resetting an unlatched supervisor is a no-op success.
  std::uint32_t reset(double t, const SupervisorInputs& in);
  const EStopState& state() const { return state_; }
  /// Latching reasons present for these inputs at time t (pure, O(1)).
  std::uint32_t evaluate(double t, const SupervisorInputs& in) const;
  /// Non-latching stop reasons for these inputs at time t (pure, O(1)).
  std::uint32_t evaluateStops(double t, const SupervisorInputs& in) const;
  /// Central-link command scale at t: 1 fresh, 0 at/after central_timeout.
  double linkScale(double t, const SupervisorInputs& in) const;

 private:
  void writeText(double t, const SupervisorInputs& in);
  /// Age of a timed source at t and the limit it crossed: the stop limit, or
  /// the latch limit (`latch`); {-1, -1} for a source without a timestamp.
  std::pair<double, double> sourceAge(std::uint32_t reason, double t, const SupervisorInputs& in,
                                      bool latch) const;
  SupervisorParams p_;
  EStopState state_;
  bool armed_ = false;
};

}  // namespace pecman::onboard
