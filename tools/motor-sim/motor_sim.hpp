// MotorSim: a simulated differential-drive motor controller (pure core).
//
// Speaks either profile on the controller side: the native protocol (one
// node, both wheels) or ODrive CANSimple (one axis node per wheel). Models:
//  * command timeout: without a velocity command for command_timeout the
//    wheels are commanded to zero (native: state kTimeout, a one-shot
//    Fault{kCommandTimeout}; ODrive: the watchdog disarms the axis with
//    WATCHDOG_TIMER_EXPIRED, like the real firmware);
//  * e-stop: native EStop(active) latches kEStop until EStop(release);
//    ODrive Estop disarms the axis with ESTOP_REQUESTED until Clear_Errors;
//  * heartbeat every heartbeat_period, encoder feedback every
//    feedback_period (per node);
//  * injected faults from a schedule: fault KIND (latched until cleared by
//    DriveControl/Clear_Errors), clear, silent (stops talking and listening:
//    a hung controller whose own timeout still stops the wheels), resume;
//  * first-order wheel dynamics: w' = (w_target - w) / tau, |w| <= max.
//
// Time t [s] is passed in; onFrame/step never read a clock. Events are
// appended to a log the caller drains (this is a tool, not a real-time path).
// Single-threaded.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shared/can/decode_any.hpp"
#include "shared/core/result.hpp"

namespace pecman::motorsim {

enum class EventKind : std::uint8_t { kFault, kClear, kSilent, kResume };

struct ScheduledEvent {
  double t = 0.0;                  ///< [s] since start
  EventKind kind = EventKind::kFault;
  can::native::FaultCode fault = can::native::FaultCode::kOvercurrent;  ///< kFault only
};

/// "overcurrent", "overvoltage", "undervoltage", "overtemperature", "encoder", "internal".
core::Result<can::native::FaultCode> parseFaultName(std::string_view name);
/// Schedule text: one event per line, "T fault KIND", "T clear", "T silent",
/// "T resume"; '#' comments. Errors name source:line.
core::Result<std::vector<ScheduledEvent>> parseSchedule(std::string_view text,
                                                        std::string_view source);

struct MotorSimParams {
  can::Profile profile = can::Profile::kNative;
  std::uint8_t native_node = 1;
  std::uint8_t odrive_left_node = 0;
  std::uint8_t odrive_right_node = 1;
  double command_timeout = 0.100;   ///< [s]
  double heartbeat_period = 0.100;  ///< [s]
  double feedback_period = 0.010;   ///< [s]
  double tau = 0.08;                ///< [s] wheel time constant
  double max_wheel_speed = 30.0;    ///< [rad/s]
  double gear_ratio = 1.0;          ///< ODrive: motor rev per wheel rev
  int left_sign = 1;                ///< ODrive motor direction, as in MotorLinkParams
  int right_sign = -1;
  std::vector<ScheduledEvent> schedule;  ///< any order; sorted on construction
  core::Result<void> validate() const;
};

struct WheelSim {
  double target = 0.0;  ///< [rad/s]
  double vel = 0.0;     ///< [rad/s]
  double pos = 0.0;     ///< [rad]
  double current = 0.0; ///< [A] rough: proportional to the acceleration
};

struct SimEvent {
  double t;
  std::string text;
};

class MotorSim {
 public:
  static constexpr std::size_t kMaxFrames = 8;

  explicit MotorSim(const MotorSimParams& p);

  void onFrame(double t, const can::CanFrame& f);
  /// Advances to time t (dt = t - previous t) and writes due frames to out
  /// (out.size() >= kMaxFrames); returns their number.
  std::size_t step(double t, std::span<can::CanFrame> out);

  const WheelSim& left() const { return wheel_[0]; }
  const WheelSim& right() const { return wheel_[1]; }
  can::native::NodeState nativeState() const { return state_; }
  can::native::FaultCode fault() const { return fault_; }
  /// ODrive axis (0 left, 1 right) error bits and state.
  std::uint32_t axisError(int a) const { return axis_[a].error; }
  can::odrive::AxisState axisState(int a) const { return axis_[a].state; }
  bool silent() const { return silent_; }

  /// Events since the last call (moved out).
  std::vector<SimEvent> drainEvents();

  /// Fault injection at run time (pecman-motor-sim: SIGUSR1 / SIGUSR2), the
  /// same as the scheduled "fault KIND" / "clear" events.
  void injectFault(double t, can::native::FaultCode code);
  void clearFaults(double t);

 private:
  void log(double t, std::string text);
  void runSchedule(double t);
  void onNative(double t, const can::Decoded& d);
  void onODrive(double t, const can::Decoded& d);
  void checkTimeout(double t);
  void integrate(double dt);
  std::size_t emit(double t, std::span<can::CanFrame> out);
  bool driving(int wheel) const;

  MotorSimParams p_;
  std::size_t next_event_ = 0;
  double last_t_ = 0.0;
  bool started_ = false;
  bool silent_ = false;
  WheelSim wheel_[2];
  // native
  can::native::NodeState state_ = can::native::NodeState::kIdle;
  can::native::FaultCode fault_ = can::native::FaultCode::kNone;
  double last_cmd_t_ = -1e300;
  bool timeout_reported_ = true;  // nothing to report before the first command
  bool pending_fault_frame_ = false;
  std::uint8_t hb_counter_ = 0;
  // odrive
  struct Axis {
    can::odrive::AxisState state = can::odrive::AxisState::kIdle;
    std::uint32_t error = 0;
    double last_cmd_t = -1e300;
    double target_rev_s = 0.0;
  } axis_[2];
  double next_hb_ = 0.0;
  double next_fb_ = 0.0;
  std::vector<SimEvent> events_;
};

}  // namespace pecman::motorsim
