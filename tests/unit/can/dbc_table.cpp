// can_dbc_table OUT: writes frames encoded by the C++ codecs, with the
// values the C++ decoders read back, for dbc_crosscheck.py to decode with
// the .dbc files in config/can (python3-canmatrix) and compare.
//
// Line format: DBC_FILE ID#DATA SIGNAL=VALUE ...
#include <cstdio>
#include <string>

#include "shared/can/native_protocol.hpp"
#include "shared/can/odrive_cansimple.hpp"

namespace {

using namespace pecman::can;

std::FILE* g_out = nullptr;

void line(const char* dbc, const CanFrame& f, const std::string& signals) {
  std::fprintf(g_out, "%s %s %s\n", dbc, formatCandump(f).c_str(), signals.c_str());
}

std::string kv(const char* name, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s=%.9g ", name, v);
  return buf;
}

void nativeRows() {
  const char* d = "pecman.dbc";
  for (const native::EStop& m : {native::EStop{true, 0, 0x0203}, native::EStop{false, 9, 0xFFFF}}) {
    const auto b = *native::decodeEStop(native::encode(m));
    line(d, native::encode(m), kv("Active", b.active) + kv("SourceNode", b.source_node) + kv("Reasons", b.reasons));
  }
  {
    const native::DriveControl m{1, native::DriveCommand::kClearFaults};
    line(d, native::encode(m), kv("Command", static_cast<int>(native::decodeDriveControl(native::encode(m))->command)));
  }
  for (const native::Fault& m : {native::Fault{1, native::FaultCode::kOvercurrent, 0, -1234},
                                 native::Fault{1, native::FaultCode::kInternal, 255, 32767}}) {
    const auto b = *native::decodeFault(native::encode(m));
    line(d, native::encode(m), kv("Code", static_cast<int>(b.code)) + kv("Wheel", b.wheel) + kv("Detail", b.detail));
  }
  for (const auto& [l, r] : {std::pair{1.0, -1.0}, std::pair{-327.68, 327.67}, std::pair{12.345, 0.004},
                            std::pair{1e6, -1e6}}) {
    native::WheelCommand m;
    m.node = 1;
    m.left = l;
    m.right = r;
    m.seq = 201;
    const auto b = *native::decodeWheelCommand(native::encode(m));
    line(d, native::encode(m),
         kv("LeftVel", b.left) + kv("RightVel", b.right) + kv("Seq", b.seq) + kv("Mode", b.mode));
  }
  for (const native::Encoder& m : {native::Encoder{1, -5, 2147483647}, native::Encoder{1, INT32_MIN, 123456}}) {
    const auto b = *native::decodeEncoder(native::encode(m));
    line(d, native::encode(m),
         kv("LeftPos", native::encoderAngle(b.left_raw)) + kv("RightPos", native::encoderAngle(b.right_raw)));
  }
  {
    const native::WheelState m{1, 12.34, -0.05, 3.21, -9.99};
    const auto b = *native::decodeWheelState(native::encode(m));
    line(d, native::encode(m), kv("LeftVel", b.left_vel) + kv("RightVel", b.right_vel) +
                                   kv("LeftCurrent", b.left_current) + kv("RightCurrent", b.right_current));
  }
  for (std::uint8_t node : {std::uint8_t{0}, std::uint8_t{1}}) {
    const native::Heartbeat m{node, native::NodeState::kTimeout, native::FaultCode::kCommandTimeout, 77,
                              native::kHeartbeatFlagTimeout};
    const auto b = *native::decodeHeartbeat(native::encode(m));
    line(d, native::encode(m), kv("State", static_cast<int>(b.state)) + kv("Fault", static_cast<int>(b.fault)) +
                                   kv("Counter", b.counter) + kv("Flags", b.flags));
  }
}

void odriveRows() {
  const char* d = "odrive-cansimple.dbc";
  for (std::uint8_t n : {std::uint8_t{0}, std::uint8_t{1}}) {
    const odrive::Heartbeat hb{n, odrive::kErrorWatchdogExpired | 0x5, odrive::AxisState::kClosedLoopControl, 3, true};
    const auto h = *odrive::decodeHeartbeat(odrive::encode(hb));
    line(d, odrive::encode(hb), kv("Axis_Error", h.axis_error) + kv("Axis_State", static_cast<int>(h.axis_state)) +
                                    kv("Procedure_Result", h.procedure_result) +
                                    kv("Trajectory_Done_Flag", h.trajectory_done));
    line(d, odrive::encode(odrive::Estop{n}), "");
    line(d, odrive::encode(odrive::ClearErrors{n}), "");
    const odrive::SetAxisState s{n, odrive::AxisState::kClosedLoopControl};
    line(d, odrive::encode(s), kv("Axis_Requested_State", static_cast<int>(odrive::decodeSetAxisState(odrive::encode(s))->state)));
    const odrive::SetControllerMode c{n, odrive::ControlMode::kVelocity, odrive::InputMode::kVelRamp};
    const auto cb = *odrive::decodeSetControllerMode(odrive::encode(c));
    line(d, odrive::encode(c), kv("Control_Mode", static_cast<int>(cb.control)) + kv("Input_Mode", static_cast<int>(cb.input)));
    for (float v : {1.0f, -2.5f, 123.456f}) {
      const odrive::SetInputVel m{n, v, -0.125f};
      const auto b = *odrive::decodeSetInputVel(odrive::encode(m));
      line(d, odrive::encode(m), kv("Input_Vel", static_cast<double>(b.vel)) +
                                     kv("Input_Torque_FF", static_cast<double>(b.torque_ff)));
      const odrive::EncoderEstimates e{n, v * 10.0f, -v};
      const auto eb = *odrive::decodeEncoderEstimates(odrive::encode(e));
      line(d, odrive::encode(e), kv("Pos_Estimate", static_cast<double>(eb.pos)) +
                                     kv("Vel_Estimate", static_cast<double>(eb.vel)));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: can_dbc_table OUT\n");
    return 2;
  }
  g_out = std::fopen(argv[1], "w");
  if (g_out == nullptr) return 1;
  nativeRows();
  odriveRows();
  return std::fclose(g_out) == 0 ? 0 : 1;
}
