#include "onboard/core/motor_link.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pecman::onboard {

namespace native = can::native;
namespace odrive = can::odrive;

namespace {
constexpr double kTwoPi = 2.0 * M_PI;
}  // namespace

core::Result<void> MotorLinkParams::validate() const {
  const auto bad = [](const std::string& what) { return core::makeError("motor." + what); };
  if (native_node < 1 || native_node > native::kMaxNode) {
    return bad("native_node = " + std::to_string(native_node) + ": expected 1..15");
  }
  if (odrive_left_node > odrive::kMaxNode || odrive_right_node > odrive::kMaxNode ||
      odrive_left_node == odrive_right_node) {
    return bad("odrive_left_node/odrive_right_node = " + std::to_string(odrive_left_node) + "/" +
               std::to_string(odrive_right_node) + ": expected two different nodes in 0..63");
  }
  if (!std::isfinite(gear_ratio) || gear_ratio <= 0.0) {
    return bad("gear_ratio = " + std::to_string(gear_ratio) + ": expected a finite value > 0");
  }
  if ((left_sign != 1 && left_sign != -1) || (right_sign != 1 && right_sign != -1)) {
    return bad("left_sign/right_sign: expected +1 or -1");
  }
  if (!(host_heartbeat_period > 0.0) || !(rearm_period > 0.0)) {
    return bad("host_heartbeat_period/rearm_period: expected periods > 0 [s]");
  }
  return {};
}

MotorLink::MotorLink(const MotorLinkParams& p) : p_(p) {}

void MotorLink::onFrame(double t, const can::CanFrame& f) {
  const can::Decoded d = can::decodeAny(f, p_.profile);
  const std::uint32_t used_before = fb_.frames_used;
  if (p_.profile == can::Profile::kODrive) {
    onODrive(t, d);
  } else {
    onNative(t, d);
  }
  if (fb_.frames_used == used_before) ++fb_.frames_ignored;
}

void MotorLink::onNative(double t, const can::Decoded& d) {
  const std::uint8_t node = p_.native_node;
  if (const auto* hb = std::get_if<native::Heartbeat>(&d); hb && hb->node == node) {
    ++fb_.frames_used;
    fb_.heartbeat_t = t;
    fb_.fault = hb->state == native::NodeState::kFault;
    fb_.fault_code = fb_.fault ? static_cast<std::uint32_t>(hb->fault) : 0;
    fb_.running = hb->state == native::NodeState::kRunning;
  } else if (const auto* ft = std::get_if<native::Fault>(&d); ft && ft->node == node) {
    ++fb_.frames_used;
    if (ft->code != native::FaultCode::kNone && ft->code != native::FaultCode::kCommandTimeout) {
      fb_.fault = true;
      fb_.fault_code = static_cast<std::uint32_t>(ft->code);
    }
  } else if (const auto* ws = std::get_if<native::WheelState>(&d); ws && ws->node == node) {
    ++fb_.frames_used;
    fb_.measured = WheelSpeeds{ws->left_vel, ws->right_vel};
  } else if (const auto* en = std::get_if<native::Encoder>(&d); en && en->node == node) {
    ++fb_.frames_used;
    if (have_native_pos_) {
      fb_.left_pos += native::encoderDelta(native_raw_l_, en->left_raw);
      fb_.right_pos += native::encoderDelta(native_raw_r_, en->right_raw);
    } else {
      fb_.left_pos = native::encoderAngle(en->left_raw);
      fb_.right_pos = native::encoderAngle(en->right_raw);
      have_native_pos_ = true;
    }
    native_raw_l_ = en->left_raw;
    native_raw_r_ = en->right_raw;
    fb_.encoder_t = t;
  }
}

void MotorLink::onODrive(double t, const can::Decoded& d) {
  const auto axisOf = [&](std::uint8_t node) {
    return node == p_.odrive_left_node ? 0 : node == p_.odrive_right_node ? 1 : -1;
  };
  if (const auto* hb = std::get_if<odrive::Heartbeat>(&d)) {
    const int a = axisOf(hb->node);
    if (a < 0) return;
    ++fb_.frames_used;
    axis_[a].hb_t = t;
    axis_[a].error = hb->axis_error;
    axis_[a].state = hb->axis_state;
    updateOdriveSummary();
  } else if (const auto* ee = std::get_if<odrive::EncoderEstimates>(&d)) {
    const int a = axisOf(ee->node);
    if (a < 0) return;
    ++fb_.frames_used;
    const int sign = a == 0 ? p_.left_sign : p_.right_sign;
    if (!std::isfinite(ee->pos) || !std::isfinite(ee->vel)) {
      fb_.fault = true;  // a controller that sends NaN estimates is not trustworthy
      fb_.fault_code |= 0x80000000u;
      return;
    }
    const double k = kTwoPi / p_.gear_ratio * sign;
    (a == 0 ? fb_.measured.left : fb_.measured.right) = static_cast<double>(ee->vel) * k;
    (a == 0 ? fb_.left_pos : fb_.right_pos) = static_cast<double>(ee->pos) * k;
    fb_.encoder_t = t;
  }
}

void MotorLink::updateOdriveSummary() {
  fb_.heartbeat_t = std::min(axis_[0].hb_t, axis_[1].hb_t);
  // ESTOP_REQUESTED is our own doing; everything else is a fault.
  const std::uint32_t err = (axis_[0].error | axis_[1].error) & ~odrive::kErrorEstopRequested;
  fb_.fault = err != 0;
  fb_.fault_code = err;
  fb_.running = axis_[0].state == odrive::AxisState::kClosedLoopControl &&
                axis_[1].state == odrive::AxisState::kClosedLoopControl;
}

std::size_t MotorLink::commandFrames(double t, const WheelSpeeds& wheels, bool estop,
                                     std::uint32_t reasons, std::span<can::CanFrame> out) {
  if (out.size() < kMaxFrames) return 0;
  WheelSpeeds w = wheels;
  if (!std::isfinite(w.left) || !std::isfinite(w.right) || estop) w = WheelSpeeds{};
  std::size_t n = 0;
  if (!estop && estop_sent_) n = releaseFrames(out);  // e-stop over: release the controllers
  return n + (p_.profile == can::Profile::kODrive
                  ? odriveFrames(t, w, estop, out.subspan(n))
                  : nativeFrames(t, w, estop, reasons, out.subspan(n)));
}

std::size_t MotorLink::nativeFrames(double t, const WheelSpeeds& w, bool estop,
                                    std::uint32_t reasons, std::span<can::CanFrame> out) {
  std::size_t n = 0;
  if (estop) {
    out[n++] = native::encode(native::EStop{true, native::kHostNode,
                                            static_cast<std::uint16_t>(reasons & 0xFFFF)});
    estop_sent_ = true;
  }
  native::WheelCommand cmd;
  cmd.node = p_.native_node;
  cmd.left = w.left;
  cmd.right = w.right;
  cmd.seq = seq_++;
  cmd.mode = estop ? 0 : 1;
  out[n++] = native::encode(cmd);
  if (!(t < next_host_hb_)) {
    native::Heartbeat hb;
    hb.node = native::kHostNode;
    hb.state = estop ? native::NodeState::kEStop : native::NodeState::kRunning;
    hb.counter = hb_counter_++;
    hb.flags = estop ? native::kHeartbeatFlagEStop : 0;
    out[n++] = native::encode(hb);
    next_host_hb_ = (std::isfinite(next_host_hb_) && t - next_host_hb_ < p_.host_heartbeat_period)
                        ? next_host_hb_ + p_.host_heartbeat_period
                        : t + p_.host_heartbeat_period;
  }
  return n;
}

std::size_t MotorLink::odriveFrames(double t, const WheelSpeeds& w, bool estop,
                                    std::span<can::CanFrame> out) {
  std::size_t n = 0;
  const std::uint8_t nodes[2] = {p_.odrive_left_node, p_.odrive_right_node};
  const double wheel[2] = {w.left, w.right};
  const int sign[2] = {p_.left_sign, p_.right_sign};
  for (int a = 0; a < 2; ++a) {
    const double rev_s = wheel[a] * p_.gear_ratio / kTwoPi * sign[a];
    out[n++] = odrive::encode(odrive::SetInputVel{nodes[a], static_cast<float>(rev_s), 0.0f});
  }
  if (estop) {
    if (p_.odrive_send_estop && !estop_sent_) {
      for (std::uint8_t node : nodes) out[n++] = odrive::encode(odrive::Estop{node});
    }
    estop_sent_ = true;
    return n;
  }
  bool idle = false;
  for (const Axis& ax : axis_) {
    idle |= ax.state == odrive::AxisState::kIdle && ax.error == 0 && std::isfinite(ax.hb_t);
  }
  if (armed_request_pending_ || (idle && !(t - last_arm_t_ < p_.rearm_period))) {
    for (std::uint8_t node : nodes) {
      out[n++] = odrive::encode(
          odrive::SetControllerMode{node, odrive::ControlMode::kVelocity, p_.odrive_input_mode});
      out[n++] = odrive::encode(
          odrive::SetAxisState{node, odrive::AxisState::kClosedLoopControl});
    }
    armed_request_pending_ = false;
    last_arm_t_ = t;
  }
  return n;
}

std::size_t MotorLink::releaseFrames(std::span<can::CanFrame> out) {
  std::size_t n = 0;
  if (p_.profile == can::Profile::kODrive) {
    // Our Estop left ESTOP_REQUESTED on the axes: clear it and re-arm.
    for (std::uint8_t node : {p_.odrive_left_node, p_.odrive_right_node}) {
      out[n++] = odrive::encode(odrive::ClearErrors{node});
    }
    armed_request_pending_ = true;
  } else {
    out[n++] = native::encode(native::EStop{false, native::kHostNode, 0});
  }
  estop_sent_ = false;
  return n;
}

std::size_t MotorLink::resetFrames(std::span<can::CanFrame> out) {
  if (out.size() < kMaxFrames) return 0;
  std::size_t n = 0;
  if (p_.profile == can::Profile::kODrive) {
    for (std::uint8_t node : {p_.odrive_left_node, p_.odrive_right_node}) {
      out[n++] = odrive::encode(odrive::ClearErrors{node});
    }
    for (Axis& ax : axis_) ax.error = 0;
    updateOdriveSummary();
    armed_request_pending_ = true;  // mode + closed loop with the next command
  } else {
    out[n++] = native::encode(native::EStop{false, native::kHostNode, 0});
    out[n++] = native::encode(native::DriveControl{p_.native_node, native::DriveCommand::kClearFaults});
  }
  fb_.fault = false;
  fb_.fault_code = 0;
  estop_sent_ = false;
  return n;
}

}  // namespace pecman::onboard
