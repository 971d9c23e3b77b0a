#include "shared/can/odrive_cansimple.hpp"

namespace pecman::can::odrive {
namespace {

bool is(const CanFrame& f, Cmd cmd, std::uint8_t dlc) {
  return !f.extended && f.id <= kMaxStandardId && cmdOf(f.id) == static_cast<std::uint8_t>(cmd) &&
         f.dlc == dlc;
}
bool isNoPayload(const CanFrame& f, Cmd cmd) { return is(f, cmd, 0) || is(f, cmd, 1); }

}  // namespace

const char* toString(AxisState s) {
  switch (s) {
    case AxisState::kUndefined: return "undefined";
    case AxisState::kIdle: return "idle";
    case AxisState::kStartupSequence: return "startup-sequence";
    case AxisState::kFullCalibration: return "full-calibration";
    case AxisState::kMotorCalibration: return "motor-calibration";
    case AxisState::kEncoderIndexSearch: return "encoder-index-search";
    case AxisState::kEncoderOffsetCalibration: return "encoder-offset-calibration";
    case AxisState::kClosedLoopControl: return "closed-loop-control";
  }
  return "unknown";
}

CanFrame encode(const Heartbeat& m) {
  CanFrame f = makeFrame(makeId(m.node, Cmd::kHeartbeat), 8);
  putU32(f, 0, m.axis_error);
  putU8(f, 4, static_cast<std::uint8_t>(m.axis_state));
  putU8(f, 5, m.procedure_result);
  putU8(f, 6, m.trajectory_done ? 1 : 0);
  return f;
}

CanFrame encode(const Estop& m) { return makeFrame(makeId(m.node, Cmd::kEstop), 0); }

CanFrame encode(const SetAxisState& m) {
  CanFrame f = makeFrame(makeId(m.node, Cmd::kSetAxisState), 4);
  putU32(f, 0, static_cast<std::uint32_t>(m.state));
  return f;
}

CanFrame encode(const EncoderEstimates& m) {
  CanFrame f = makeFrame(makeId(m.node, Cmd::kGetEncoderEstimates), 8);
  putF32(f, 0, m.pos);
  putF32(f, 4, m.vel);
  return f;
}

CanFrame encode(const SetControllerMode& m) {
  CanFrame f = makeFrame(makeId(m.node, Cmd::kSetControllerMode), 8);
  putU32(f, 0, static_cast<std::uint32_t>(m.control));
  putU32(f, 4, static_cast<std::uint32_t>(m.input));
  return f;
}

CanFrame encode(const SetInputVel& m) {
  CanFrame f = makeFrame(makeId(m.node, Cmd::kSetInputVel), 8);
  putF32(f, 0, m.vel);
  putF32(f, 4, m.torque_ff);
  return f;
}

CanFrame encode(const ClearErrors& m) { return makeFrame(makeId(m.node, Cmd::kClearErrors), 0); }

std::optional<Heartbeat> decodeHeartbeat(const CanFrame& f) {
  if (!is(f, Cmd::kHeartbeat, 8)) return std::nullopt;
  Heartbeat m;
  m.node = nodeOf(f.id);
  m.axis_error = getU32(f, 0);
  m.axis_state = static_cast<AxisState>(getU8(f, 4));
  m.procedure_result = getU8(f, 5);
  m.trajectory_done = (getU8(f, 6) & 1) != 0;
  return m;
}

std::optional<Estop> decodeEstop(const CanFrame& f) {
  if (!isNoPayload(f, Cmd::kEstop)) return std::nullopt;
  return Estop{nodeOf(f.id)};
}

std::optional<SetAxisState> decodeSetAxisState(const CanFrame& f) {
  if (!is(f, Cmd::kSetAxisState, 4)) return std::nullopt;
  return SetAxisState{nodeOf(f.id), static_cast<AxisState>(getU32(f, 0))};
}

std::optional<EncoderEstimates> decodeEncoderEstimates(const CanFrame& f) {
  if (!is(f, Cmd::kGetEncoderEstimates, 8)) return std::nullopt;
  return EncoderEstimates{nodeOf(f.id), getF32(f, 0), getF32(f, 4)};
}

std::optional<SetControllerMode> decodeSetControllerMode(const CanFrame& f) {
  if (!is(f, Cmd::kSetControllerMode, 8)) return std::nullopt;
  return SetControllerMode{nodeOf(f.id), static_cast<ControlMode>(getU32(f, 0)),
                           static_cast<InputMode>(getU32(f, 4))};
}

std::optional<SetInputVel> decodeSetInputVel(const CanFrame& f) {
  if (!is(f, Cmd::kSetInputVel, 8)) return std::nullopt;
  return SetInputVel{nodeOf(f.id), getF32(f, 0), getF32(f, 4)};
}

std::optional<ClearErrors> decodeClearErrors(const CanFrame& f) {
  if (!isNoPayload(f, Cmd::kClearErrors)) return std::nullopt;
  return ClearErrors{nodeOf(f.id)};
}

}  // namespace pecman::can::odrive
