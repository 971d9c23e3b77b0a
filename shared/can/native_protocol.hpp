// The project's own CAN protocol for a differential-drive motor controller
// ("native" profile, config name "pecman"). Normative description: docs/CAN.md; machine-readable:
// config/can/pecman.dbc. Keep all three in step.
//
// 11-bit ids, little endian. Node 0 is the onboard host, motor controllers
// are nodes 1..15; per-node messages use id = base + node. Velocities are
// wheel angular velocities [rad/s], positive = the wheel drives the robot
// forward (the controller applies any mounting sign).
//
// Encoders are total: values out of range saturate, NaN encodes as 0.
// Decoders return nullopt unless the id (and node) match and dlc is exactly
// the documented length; they never read past data[dlc - 1] or data[7].
#pragma once

#include <cstdint>
#include <optional>

#include "shared/can/can_frame.hpp"

namespace pecman::can::native {

inline constexpr std::uint8_t kHostNode = 0;
inline constexpr std::uint8_t kMaxNode = 15;

// Ids (base; add the node where noted). Lowest id = highest bus priority.
inline constexpr std::uint32_t kIdEStop = 0x001;          ///< broadcast, any sender
inline constexpr std::uint32_t kIdDriveControl = 0x020;   ///< + motor node, host -> motor
inline constexpr std::uint32_t kIdFault = 0x080;          ///< + motor node, motor -> host
inline constexpr std::uint32_t kIdWheelCommand = 0x100;   ///< + motor node, host -> motor
inline constexpr std::uint32_t kIdEncoder = 0x180;        ///< + motor node, motor -> host
inline constexpr std::uint32_t kIdWheelState = 0x200;     ///< + motor node, motor -> host
inline constexpr std::uint32_t kIdHeartbeat = 0x700;      ///< + node (0 = host), every node

// Scaling (value = raw * LSB).
inline constexpr double kVelLsb = 0.01;        ///< [rad/s] per bit (int16)
inline constexpr double kPosLsb = 1e-4;        ///< [rad] per bit (int32, wraps)
inline constexpr double kCurrentLsb = 0.01;    ///< [A] per bit (int16)

// Timing defaults (docs/CAN.md "Timing").
inline constexpr double kDefaultCommandPeriod = 0.020;    ///< host sends WheelCommand at 50 Hz
inline constexpr double kDefaultCommandTimeout = 0.100;   ///< motor stops without a command this long
inline constexpr double kDefaultHeartbeatPeriod = 0.100;  ///< every node
inline constexpr double kDefaultFeedbackPeriod = 0.010;   ///< Encoder and WheelState

/// Node state carried in heartbeats. Unknown raw values survive a round trip.
enum class NodeState : std::uint8_t {
  kBoot = 0,
  kIdle = 1,     ///< powered, not driving (mode 0 or no command yet)
  kRunning = 2,  ///< following WheelCommand
  kEStop = 3,    ///< e-stop latched until an EStop release frame
  kFault = 4,    ///< a fault latched until DriveControl clear-faults
  kTimeout = 5,  ///< stopped: no WheelCommand for the command timeout
};

enum class FaultCode : std::uint8_t {
  kNone = 0,
  kOvercurrent = 1,
  kOvervoltage = 2,
  kUndervoltage = 3,
  kOvertemperature = 4,
  kEncoder = 5,
  kCommandTimeout = 6,  ///< reported once when the command timeout fires (not latched)
  kInternal = 7,
};

const char* toString(NodeState s);
const char* toString(FaultCode c);

/// 0x001, dlc 4. active: stop everything now (latched on the motor side);
/// !active: release. reasons: sender's reason bitmask (onboard: EStopReason).
struct EStop {
  bool active = true;
  std::uint8_t source_node = kHostNode;
  std::uint16_t reasons = 0;
  friend bool operator==(const EStop&, const EStop&) = default;
};

enum class DriveCommand : std::uint8_t { kNone = 0, kClearFaults = 1, kDisable = 2 };
/// 0x020 + node, dlc 2.
struct DriveControl {
  std::uint8_t node = 1;
  DriveCommand command = DriveCommand::kClearFaults;
  friend bool operator==(const DriveControl&, const DriveControl&) = default;
};

/// 0x080 + node, dlc 4. Sent when a fault is raised. wheel: 0 left, 1 right,
/// 0xFF controller. detail: fault-specific raw value (docs/CAN.md).
struct Fault {
  std::uint8_t node = 1;
  FaultCode code = FaultCode::kNone;
  std::uint8_t wheel = 0xFF;
  std::int16_t detail = 0;
  friend bool operator==(const Fault&, const Fault&) = default;
};

/// 0x100 + node, dlc 6. mode 0: disable (zero torque, coast to rest);
/// 1: velocity control. seq: rolling counter, +1 per frame.
struct WheelCommand {
  std::uint8_t node = 1;
  double left = 0.0;   ///< [rad/s], kVelLsb resolution, saturates at +-327.67
  double right = 0.0;  ///< [rad/s]
  std::uint8_t seq = 0;
  std::uint8_t mode = 1;
};

/// 0x180 + node, dlc 8. Wheel angles, wrapping modulo 2^32 * kPosLsb.
struct Encoder {
  std::uint8_t node = 1;
  std::int32_t left_raw = 0;   ///< [kPosLsb rad]
  std::int32_t right_raw = 0;  ///< [kPosLsb rad]
  friend bool operator==(const Encoder&, const Encoder&) = default;
};

/// 0x200 + node, dlc 8. Measured wheel velocities and phase currents.
struct WheelState {
  std::uint8_t node = 1;
  double left_vel = 0.0;       ///< [rad/s]
  double right_vel = 0.0;      ///< [rad/s]
  double left_current = 0.0;   ///< [A]
  double right_current = 0.0;  ///< [A]
};

/// 0x700 + node, dlc 4.
struct Heartbeat {
  std::uint8_t node = 0;
  NodeState state = NodeState::kBoot;
  FaultCode fault = FaultCode::kNone;
  std::uint8_t counter = 0;  ///< +1 per heartbeat, wraps
  std::uint8_t flags = 0;    ///< bit0 command timeout active, bit1 e-stop latched
  friend bool operator==(const Heartbeat&, const Heartbeat&) = default;
};
inline constexpr std::uint8_t kHeartbeatFlagTimeout = 0x01;
inline constexpr std::uint8_t kHeartbeatFlagEStop = 0x02;

CanFrame encode(const EStop& m);
CanFrame encode(const DriveControl& m);
CanFrame encode(const Fault& m);
CanFrame encode(const WheelCommand& m);
CanFrame encode(const Encoder& m);
CanFrame encode(const WheelState& m);
CanFrame encode(const Heartbeat& m);

std::optional<EStop> decodeEStop(const CanFrame& f);
std::optional<DriveControl> decodeDriveControl(const CanFrame& f);
std::optional<Fault> decodeFault(const CanFrame& f);
std::optional<WheelCommand> decodeWheelCommand(const CanFrame& f);
std::optional<Encoder> decodeEncoder(const CanFrame& f);
std::optional<WheelState> decodeWheelState(const CanFrame& f);
std::optional<Heartbeat> decodeHeartbeat(const CanFrame& f);

/// Wheel angle [rad] from a raw encoder count; and the signed difference
/// b - a of two raw counts across a wrap, in rad.
inline double encoderAngle(std::int32_t raw) { return raw * kPosLsb; }
inline double encoderDelta(std::int32_t a, std::int32_t b) {
  const auto d = static_cast<std::int32_t>(static_cast<std::uint32_t>(b) - static_cast<std::uint32_t>(a));
  return d * kPosLsb;
}

}  // namespace pecman::can::native
