#include "shared/can/decode_any.hpp"

#include <string>

namespace pecman::can {
namespace {

Decoded decodeNative(const CanFrame& f) {
  using namespace native;
  if (auto m = decodeEStop(f)) return *m;
  if (auto m = decodeDriveControl(f)) return *m;
  if (auto m = decodeFault(f)) return *m;
  if (auto m = decodeWheelCommand(f)) return *m;
  if (auto m = decodeEncoder(f)) return *m;
  if (auto m = decodeWheelState(f)) return *m;
  if (auto m = decodeHeartbeat(f)) return *m;
  const auto in = [&](std::uint32_t base) { return f.id >= base && f.id <= base + kMaxNode; };
  if (f.id == kIdEStop || in(kIdDriveControl) || in(kIdFault) || in(kIdWheelCommand) ||
      in(kIdEncoder) || in(kIdWheelState) || in(kIdHeartbeat)) {
    return Malformed{"known native id with the wrong dlc"};
  }
  return Unknown{};
}

Decoded decodeODrive(const CanFrame& f) {
  using namespace odrive;
  switch (static_cast<Cmd>(cmdOf(f.id))) {
    case Cmd::kHeartbeat:
      if (auto m = decodeHeartbeat(f)) return *m;
      break;
    case Cmd::kEstop:
      if (auto m = decodeEstop(f)) return *m;
      break;
    case Cmd::kSetAxisState:
      if (auto m = decodeSetAxisState(f)) return *m;
      break;
    case Cmd::kGetEncoderEstimates:
      if (auto m = decodeEncoderEstimates(f)) return *m;
      break;
    case Cmd::kSetControllerMode:
      if (auto m = decodeSetControllerMode(f)) return *m;
      break;
    case Cmd::kSetInputVel:
      if (auto m = decodeSetInputVel(f)) return *m;
      break;
    case Cmd::kClearErrors:
      if (auto m = decodeClearErrors(f)) return *m;
      break;
    default:
      return Unknown{};
  }
  return Malformed{"known ODrive command with the wrong dlc"};
}

}  // namespace

core::Result<Profile> parseProfile(std::string_view name) {
  if (name == "pecman" || name == "native") return Profile::kNative;
  if (name == "odrive") return Profile::kODrive;
  return core::makeError("CAN profile '" + std::string(name) +
                         "': expected 'pecman' (own protocol) or 'odrive' (CANSimple)");
}

const char* toString(Profile p) { return p == Profile::kODrive ? "odrive" : "pecman"; }

Decoded decodeAny(const CanFrame& f, Profile profile) {
  if (f.dlc > kMaxDlc) return Malformed{"dlc above 8"};
  if (!f.wellFormed()) return Malformed{"id does not fit its format"};
  if (f.extended) return Unknown{};
  return profile == Profile::kODrive ? decodeODrive(f) : decodeNative(f);
}

std::size_t decodeAnyBytes(const std::uint8_t* bytes, std::size_t size) {
  if (bytes == nullptr || size == 0) return decodeAny(CanFrame{}, Profile::kNative).index();
  std::uint8_t buf[14] = {};
  for (std::size_t i = 0; i < sizeof buf && i < size; ++i) buf[i] = bytes[i];
  const Profile profile = (buf[0] & 1) != 0 ? Profile::kODrive : Profile::kNative;
  CanFrame f;
  const std::uint32_t raw = std::uint32_t{buf[1]} | std::uint32_t{buf[2]} << 8 |
                            std::uint32_t{buf[3]} << 16 | std::uint32_t{buf[4]} << 24;
  f.extended = (raw >> 31) != 0;
  f.id = raw & 0x7FFFFFFF;
  f.dlc = buf[5];
  for (std::size_t i = 0; i < 8; ++i) f.data[i] = buf[6 + i];
  return decodeAny(f, profile).index();
}

}  // namespace pecman::can
