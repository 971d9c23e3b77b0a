// ODrive CANSimple profile (firmware 0.6 layouts): the subset a velocity-
// controlled differential drive needs. One ODrive axis = one CAN node = one
// wheel. 11-bit id = node_id << 5 | cmd_id, node 0..63, little endian,
// float32 IEEE 754. See docs/CAN.md and config/can/odrive-cansimple.dbc.
//
// Decoders return nullopt unless the id is the right command and dlc is the
// documented length (Estop and Clear_Errors accept dlc 0 or 1; older
// firmware sends 0). Float fields are returned as sent, NaN included: the
// consumer decides (MotorLink treats non-finite feedback as a fault).
#pragma once

#include <cstdint>
#include <optional>

#include "shared/can/can_frame.hpp"

namespace pecman::can::odrive {

inline constexpr std::uint8_t kMaxNode = 0x3F;

enum class Cmd : std::uint8_t {
  kHeartbeat = 0x01,          ///< ODrive -> host, 100 ms default
  kEstop = 0x02,              ///< host -> ODrive, no payload
  kSetAxisState = 0x07,       ///< host -> ODrive
  kGetEncoderEstimates = 0x09,///< ODrive -> host, 10 ms default
  kSetControllerMode = 0x0B,  ///< host -> ODrive
  kSetInputVel = 0x0D,        ///< host -> ODrive
  kClearErrors = 0x18,        ///< host -> ODrive
};

inline constexpr std::uint32_t makeId(std::uint8_t node, Cmd cmd) {
  return (std::uint32_t{node} & kMaxNode) << 5 | static_cast<std::uint32_t>(cmd);
}
inline constexpr std::uint8_t nodeOf(std::uint32_t id) { return static_cast<std::uint8_t>((id >> 5) & kMaxNode); }
inline constexpr std::uint8_t cmdOf(std::uint32_t id) { return static_cast<std::uint8_t>(id & 0x1F); }

enum class AxisState : std::uint32_t {
  kUndefined = 0,
  kIdle = 1,
  kStartupSequence = 2,
  kFullCalibration = 3,
  kMotorCalibration = 4,
  kEncoderIndexSearch = 6,
  kEncoderOffsetCalibration = 7,
  kClosedLoopControl = 8,
};
enum class ControlMode : std::uint32_t { kVoltage = 0, kTorque = 1, kVelocity = 2, kPosition = 3 };
enum class InputMode : std::uint32_t { kInactive = 0, kPassthrough = 1, kVelRamp = 2 };

// Axis error bits used by this project (ODrive 0.6 ODriveError; a real
// ODrive sets others too, any non-zero value is treated as a fault).
inline constexpr std::uint32_t kErrorDcBusOverCurrent = 0x00000400;
inline constexpr std::uint32_t kErrorCurrentLimitViolation = 0x00001000;
inline constexpr std::uint32_t kErrorMotorOverTemp = 0x00002000;
inline constexpr std::uint32_t kErrorWatchdogExpired = 0x01000000;
inline constexpr std::uint32_t kErrorEstopRequested = 0x02000000;

/// 0x01, dlc 8: u32 axis_error, u8 axis_state, u8 procedure_result,
/// u8 trajectory_done (bit 0), u8 reserved.
struct Heartbeat {
  std::uint8_t node = 0;
  std::uint32_t axis_error = 0;
  AxisState axis_state = AxisState::kIdle;
  std::uint8_t procedure_result = 0;
  bool trajectory_done = false;
  friend bool operator==(const Heartbeat&, const Heartbeat&) = default;
};

/// 0x02, dlc 0: disarm the axis now (latched: needs Clear_Errors).
struct Estop {
  std::uint8_t node = 0;
  friend bool operator==(const Estop&, const Estop&) = default;
};

/// 0x07, dlc 4: u32 requested state.
struct SetAxisState {
  std::uint8_t node = 0;
  AxisState state = AxisState::kClosedLoopControl;
  friend bool operator==(const SetAxisState&, const SetAxisState&) = default;
};

/// 0x09, dlc 8: f32 pos [rev], f32 vel [rev/s] (motor side of any gearbox).
struct EncoderEstimates {
  std::uint8_t node = 0;
  float pos = 0.0f;
  float vel = 0.0f;
};

/// 0x0B, dlc 8: u32 control mode, u32 input mode.
struct SetControllerMode {
  std::uint8_t node = 0;
  ControlMode control = ControlMode::kVelocity;
  InputMode input = InputMode::kPassthrough;
  friend bool operator==(const SetControllerMode&, const SetControllerMode&) = default;
};

/// 0x0D, dlc 8: f32 vel [rev/s], f32 torque feed-forward [Nm].
struct SetInputVel {
  std::uint8_t node = 0;
  float vel = 0.0f;
  float torque_ff = 0.0f;
};

/// 0x18, dlc 0 (or 1 in 0.6: identify byte, ignored here).
struct ClearErrors {
  std::uint8_t node = 0;
  friend bool operator==(const ClearErrors&, const ClearErrors&) = default;
};

CanFrame encode(const Heartbeat& m);
CanFrame encode(const Estop& m);
CanFrame encode(const SetAxisState& m);
CanFrame encode(const EncoderEstimates& m);
CanFrame encode(const SetControllerMode& m);
CanFrame encode(const SetInputVel& m);
CanFrame encode(const ClearErrors& m);

std::optional<Heartbeat> decodeHeartbeat(const CanFrame& f);
std::optional<Estop> decodeEstop(const CanFrame& f);
std::optional<SetAxisState> decodeSetAxisState(const CanFrame& f);
std::optional<EncoderEstimates> decodeEncoderEstimates(const CanFrame& f);
std::optional<SetControllerMode> decodeSetControllerMode(const CanFrame& f);
std::optional<SetInputVel> decodeSetInputVel(const CanFrame& f);
std::optional<ClearErrors> decodeClearErrors(const CanFrame& f);

const char* toString(AxisState s);

}  // namespace pecman::can::odrive
