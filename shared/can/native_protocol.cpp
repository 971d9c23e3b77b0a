#include "shared/can/native_protocol.hpp"

namespace pecman::can::native {
namespace {

// Node of a per-node frame with the given base id, or -1 if it is not one.
int nodeOf(const CanFrame& f, std::uint32_t base) {
  if (f.extended || f.id < base || f.id > base + kMaxNode) return -1;
  return static_cast<int>(f.id - base);
}

bool fits(const CanFrame& f, std::uint8_t dlc) { return !f.extended && f.dlc == dlc; }

std::uint8_t nodeBits(std::uint8_t node) { return node & kMaxNode; }

}  // namespace

const char* toString(NodeState s) {
  switch (s) {
    case NodeState::kBoot: return "boot";
    case NodeState::kIdle: return "idle";
    case NodeState::kRunning: return "running";
    case NodeState::kEStop: return "estop";
    case NodeState::kFault: return "fault";
    case NodeState::kTimeout: return "timeout";
  }
  return "unknown";
}

const char* toString(FaultCode c) {
  switch (c) {
    case FaultCode::kNone: return "none";
    case FaultCode::kOvercurrent: return "overcurrent";
    case FaultCode::kOvervoltage: return "overvoltage";
    case FaultCode::kUndervoltage: return "undervoltage";
    case FaultCode::kOvertemperature: return "overtemperature";
    case FaultCode::kEncoder: return "encoder";
    case FaultCode::kCommandTimeout: return "command-timeout";
    case FaultCode::kInternal: return "internal";
  }
  return "unknown";
}

CanFrame encode(const EStop& m) {
  CanFrame f = makeFrame(kIdEStop, 4);
  putU8(f, 0, m.active ? 1 : 0);
  putU8(f, 1, m.source_node);
  putU16(f, 2, m.reasons);
  return f;
}

CanFrame encode(const DriveControl& m) {
  CanFrame f = makeFrame(kIdDriveControl + nodeBits(m.node), 2);
  putU8(f, 0, static_cast<std::uint8_t>(m.command));
  return f;
}

CanFrame encode(const Fault& m) {
  CanFrame f = makeFrame(kIdFault + nodeBits(m.node), 4);
  putU8(f, 0, static_cast<std::uint8_t>(m.code));
  putU8(f, 1, m.wheel);
  putI16(f, 2, m.detail);
  return f;
}

CanFrame encode(const WheelCommand& m) {
  CanFrame f = makeFrame(kIdWheelCommand + nodeBits(m.node), 6);
  putI16(f, 0, toFixed16(m.left, kVelLsb));
  putI16(f, 2, toFixed16(m.right, kVelLsb));
  putU8(f, 4, m.seq);
  putU8(f, 5, m.mode);
  return f;
}

CanFrame encode(const Encoder& m) {
  CanFrame f = makeFrame(kIdEncoder + nodeBits(m.node), 8);
  putI32(f, 0, m.left_raw);
  putI32(f, 4, m.right_raw);
  return f;
}

CanFrame encode(const WheelState& m) {
  CanFrame f = makeFrame(kIdWheelState + nodeBits(m.node), 8);
  putI16(f, 0, toFixed16(m.left_vel, kVelLsb));
  putI16(f, 2, toFixed16(m.right_vel, kVelLsb));
  putI16(f, 4, toFixed16(m.left_current, kCurrentLsb));
  putI16(f, 6, toFixed16(m.right_current, kCurrentLsb));
  return f;
}

CanFrame encode(const Heartbeat& m) {
  CanFrame f = makeFrame(kIdHeartbeat + nodeBits(m.node), 4);
  putU8(f, 0, static_cast<std::uint8_t>(m.state));
  putU8(f, 1, static_cast<std::uint8_t>(m.fault));
  putU8(f, 2, m.counter);
  putU8(f, 3, m.flags);
  return f;
}

std::optional<EStop> decodeEStop(const CanFrame& f) {
  if (f.id != kIdEStop || !fits(f, 4)) return std::nullopt;
  return EStop{(getU8(f, 0) & 1) != 0, getU8(f, 1), getU16(f, 2)};
}

std::optional<DriveControl> decodeDriveControl(const CanFrame& f) {
  const int node = nodeOf(f, kIdDriveControl);
  if (node < 0 || !fits(f, 2)) return std::nullopt;
  return DriveControl{static_cast<std::uint8_t>(node), static_cast<DriveCommand>(getU8(f, 0))};
}

std::optional<Fault> decodeFault(const CanFrame& f) {
  const int node = nodeOf(f, kIdFault);
  if (node < 0 || !fits(f, 4)) return std::nullopt;
  return Fault{static_cast<std::uint8_t>(node), static_cast<FaultCode>(getU8(f, 0)), getU8(f, 1),
               getI16(f, 2)};
}

std::optional<WheelCommand> decodeWheelCommand(const CanFrame& f) {
  const int node = nodeOf(f, kIdWheelCommand);
  if (node < 0 || !fits(f, 6)) return std::nullopt;
  WheelCommand m;
  m.node = static_cast<std::uint8_t>(node);
  m.left = getI16(f, 0) * kVelLsb;
  m.right = getI16(f, 2) * kVelLsb;
  m.seq = getU8(f, 4);
  m.mode = getU8(f, 5);
  return m;
}

std::optional<Encoder> decodeEncoder(const CanFrame& f) {
  const int node = nodeOf(f, kIdEncoder);
  if (node < 0 || !fits(f, 8)) return std::nullopt;
  return Encoder{static_cast<std::uint8_t>(node), getI32(f, 0), getI32(f, 4)};
}

std::optional<WheelState> decodeWheelState(const CanFrame& f) {
  const int node = nodeOf(f, kIdWheelState);
  if (node < 0 || !fits(f, 8)) return std::nullopt;
  WheelState m;
  m.node = static_cast<std::uint8_t>(node);
  m.left_vel = getI16(f, 0) * kVelLsb;
  m.right_vel = getI16(f, 2) * kVelLsb;
  m.left_current = getI16(f, 4) * kCurrentLsb;
  m.right_current = getI16(f, 6) * kCurrentLsb;
  return m;
}

std::optional<Heartbeat> decodeHeartbeat(const CanFrame& f) {
  const int node = nodeOf(f, kIdHeartbeat);
  if (node < 0 || !fits(f, 4)) return std::nullopt;
  return Heartbeat{static_cast<std::uint8_t>(node), static_cast<NodeState>(getU8(f, 0)),
                   static_cast<FaultCode>(getU8(f, 1)), getU8(f, 2), getU8(f, 3)};
}

}  // namespace pecman::can::native
