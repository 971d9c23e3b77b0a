// MotorLink: the host side of a motor-controller CAN profile (pure).
//
// Turns wheel-speed commands and the e-stop state into the frames of the
// chosen profile, and received frames into MotorFeedback (heartbeat age,
// faults, encoder). No sockets: the caller moves frames to and from a
// CanBus driver. O(1) per call, no allocation. Single-threaded: the CAN
// receive thread must hand frames over (e.g. SpscRing) to the thread that
// owns the MotorLink.
//
// Profiles (docs/CAN.md):
//  * native ("pecman"): one controller node drives both wheels. Every tick:
//    WheelCommand, or while e-stopped EStop(active) first, then a zero
//    WheelCommand in mode 0. Host heartbeat every host_heartbeat_period.
//  * odrive: one node per wheel. First tick (and after a reset, and every
//    rearm_period while an axis reports IDLE without error):
//    Set_Controller_Mode(VELOCITY, input mode) + Set_Axis_State(CLOSED_LOOP).
//    Every tick Set_Input_Vel per axis; while e-stopped Set_Input_Vel(0)
//    first and, once per e-stop when odrive_send_estop, Estop per axis.
// When the e-stop input goes from active to inactive (the supervisor was
// reset, or it armed after start-up) the first frames of that tick release
// the controllers: native EStop(release); ODrive Clear_Errors + re-arm.
#pragma once

#include <cstdint>
#include <span>

#include "onboard/core/estop_supervisor.hpp"
#include "onboard/core/velocity_limiter.hpp"
#include "shared/can/decode_any.hpp"

namespace pecman::onboard {

struct MotorLinkParams {
  can::Profile profile = can::Profile::kNative;
  std::uint8_t native_node = 1;        ///< 1..15
  std::uint8_t odrive_left_node = 0;   ///< 0..63
  std::uint8_t odrive_right_node = 1;  ///< 0..63, != left
  double gear_ratio = 1.0;             ///< motor revolutions per wheel revolution (ODrive)
  int left_sign = 1;                   ///< +1/-1: motor direction for forward wheel motion (ODrive)
  int right_sign = -1;                 ///< mirrored mounting is the usual case
  can::odrive::InputMode odrive_input_mode = can::odrive::InputMode::kPassthrough;
  bool odrive_send_estop = true;
  double host_heartbeat_period = 0.1;  ///< [s] native host heartbeat
  double rearm_period = 0.5;           ///< [s] ODrive closed-loop re-request
  core::Result<void> validate() const;
};

struct MotorFeedback {
  double heartbeat_t = kNever;  ///< [s] oldest last-heartbeat time over the nodes
  bool fault = false;           ///< a node reports a fault (not counting our own e-stop)
  std::uint32_t fault_code = 0; ///< native FaultCode, or OR of the ODrive axis errors
  bool running = false;         ///< every node follows velocity commands
  WheelSpeeds measured;         ///< [rad/s] wheel velocities
  double left_pos = 0.0;        ///< [rad] wheel angle (native: unwrapped from the first frame)
  double right_pos = 0.0;       ///< [rad]
  double encoder_t = kNever;    ///< [s] last encoder frame
  std::uint32_t frames_used = 0;
  std::uint32_t frames_ignored = 0;
};

class MotorLink {
 public:
  /// Upper bound of frames produced by one commandFrames/resetFrames call.
  static constexpr std::size_t kMaxFrames = 8;

  explicit MotorLink(const MotorLinkParams& p);

  /// Feeds one received frame (t = receive time [s]). Frames of other
  /// nodes or profiles are counted and ignored.
  void onFrame(double t, const can::CanFrame& f);
  /// Frames for this control tick; returns how many were written to out
  /// (out.size() >= kMaxFrames). estop: command zero now. reasons: the
  /// supervisor's reason mask (sent in the native EStop frame).
  std::size_t commandFrames(double t, const WheelSpeeds& wheels, bool estop, std::uint32_t reasons,
                            std::span<can::CanFrame> out);
  /// Frames that release an e-stop and clear controller faults (send them
  /// when the supervisor has been reset). Also clears the local fault flag;
  /// a fault that persists comes back with the next heartbeat.
  std::size_t resetFrames(std::span<can::CanFrame> out);

  const MotorFeedback& feedback() const { return fb_; }
  const MotorLinkParams& params() const { return p_; }

 private:
  void onNative(double t, const can::Decoded& d);
  void onODrive(double t, const can::Decoded& d);
  std::size_t nativeFrames(double t, const WheelSpeeds& w, bool estop, std::uint32_t reasons,
                           std::span<can::CanFrame> out);
  std::size_t odriveFrames(double t, const WheelSpeeds& w, bool estop, std::span<can::CanFrame> out);
  std::size_t releaseFrames(std::span<can::CanFrame> out);
  void updateOdriveSummary();

  MotorLinkParams p_;
  MotorFeedback fb_;
  std::uint8_t seq_ = 0;
  std::uint8_t hb_counter_ = 0;
  double next_host_hb_ = kNever;
  bool estop_sent_ = false;
  bool armed_request_pending_ = true;  // ODrive: send mode + closed loop on the next tick
  double last_arm_t_ = kNever;
  bool have_native_pos_ = false;
  std::int32_t native_raw_l_ = 0, native_raw_r_ = 0;
  struct Axis {
    double hb_t = kNever;
    std::uint32_t error = 0;
    can::odrive::AxisState state = can::odrive::AxisState::kUndefined;
  } axis_[2];
};

}  // namespace pecman::onboard
