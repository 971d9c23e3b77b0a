// Fuzz target can_frames: every CAN decoder of both profiles on any frame.
//
// Input (see decodeAnyBytes): byte 0 bit 0 = profile, bytes 1..4 = id (LE,
// bit 31 = extended), byte 5 = dlc (any value, also > 8), bytes 6..13 = data.
// Properties:
//   - decodeAny and all 14 single decoders never crash or read past data[7];
//   - decodeAnyBytes agrees with decodeAny on the same frame;
//   - a decoded message re-encodes to a well-formed frame g whose decoding
//     re-encodes to g again (encode . decode is idempotent), in both profiles;
//   - a single decoder and decodeAny agree on whether the frame is that message.
#include <variant>

#include "shared/can/decode_any.hpp"
#include "tests/fuzz/byte_reader.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace {

using namespace pecman::can;
using pecman::fuzz::fuzzCheck;

CanFrame frameFromBytes(pecman::fuzz::ByteReader& in, Profile& profile) {
  profile = (in.u8() & 1u) != 0 ? Profile::kODrive : Profile::kNative;
  const std::uint32_t raw = in.u32();
  CanFrame f;
  f.extended = (raw >> 31) != 0;
  f.id = raw & 0x7FFFFFFF;
  f.dlc = in.u8();
  for (auto& b : f.data) b = in.u8();
  return f;
}

/// encode(decoded) for message alternatives; nullopt for Unknown/Malformed.
std::optional<CanFrame> reencode(const Decoded& d) {
  return std::visit(
      [](const auto& m) -> std::optional<CanFrame> {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, Unknown> || std::is_same_v<M, Malformed>) {
          return std::nullopt;
        } else {
          return encode(m);
        }
      },
      d);
}

void checkIdempotent(const CanFrame& f, Profile profile) {
  const Decoded d = decodeAny(f, profile);
  if (std::holds_alternative<Malformed>(d)) {
    fuzzCheck(std::get<Malformed>(d).why != nullptr, "Malformed.why is null");
  }
  const auto g = reencode(d);
  if (!g) return;
  fuzzCheck(g->wellFormed(), "re-encoded frame is not well formed");
  const Decoded d2 = decodeAny(*g, profile);
  fuzzCheck(d2.index() == d.index(), "re-encoded frame decodes to another message");
  const auto g2 = reencode(d2);
  fuzzCheck(g2.has_value() && *g2 == *g, "encode(decode(encode(decode(f)))) != encode(decode(f))");
}

template <class Msg, class Fn>
void agree(const CanFrame& f, const Decoded& any, Fn decoder) {
  const bool single = decoder(f).has_value();
  fuzzCheck(single == std::holds_alternative<Msg>(any), "single decoder and decodeAny disagree");
}

void singleDecoders(const CanFrame& f) {
  // decodeAny refuses malformed and extended frames first; the single decoders
  // must be total on those too (they are public API), so call them always.
  const Decoded nat = decodeAny(f, Profile::kNative);
  const Decoded odr = decodeAny(f, Profile::kODrive);
  const bool plain = f.wellFormed() && !f.extended;
  (void)native::decodeEStop(f);
  (void)native::decodeDriveControl(f);
  (void)native::decodeFault(f);
  (void)native::decodeWheelCommand(f);
  (void)native::decodeEncoder(f);
  (void)native::decodeWheelState(f);
  (void)native::decodeHeartbeat(f);
  (void)odrive::decodeHeartbeat(f);
  (void)odrive::decodeEstop(f);
  (void)odrive::decodeSetAxisState(f);
  (void)odrive::decodeEncoderEstimates(f);
  (void)odrive::decodeSetControllerMode(f);
  (void)odrive::decodeSetInputVel(f);
  (void)odrive::decodeClearErrors(f);
  if (!plain) return;
  agree<odrive::Heartbeat>(f, odr, odrive::decodeHeartbeat);
  agree<odrive::Estop>(f, odr, odrive::decodeEstop);
  agree<odrive::SetAxisState>(f, odr, odrive::decodeSetAxisState);
  agree<odrive::EncoderEstimates>(f, odr, odrive::decodeEncoderEstimates);
  agree<odrive::SetControllerMode>(f, odr, odrive::decodeSetControllerMode);
  agree<odrive::SetInputVel>(f, odr, odrive::decodeSetInputVel);
  agree<odrive::ClearErrors>(f, odr, odrive::decodeClearErrors);
  // Native ids do not overlap, so each decoder alone must match decodeAny.
  agree<native::EStop>(f, nat, native::decodeEStop);
  agree<native::DriveControl>(f, nat, native::decodeDriveControl);
  agree<native::Fault>(f, nat, native::decodeFault);
  agree<native::WheelCommand>(f, nat, native::decodeWheelCommand);
  agree<native::Encoder>(f, nat, native::decodeEncoder);
  agree<native::WheelState>(f, nat, native::decodeWheelState);
  agree<native::Heartbeat>(f, nat, native::decodeHeartbeat);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pecman::fuzz::ByteReader in(data, size);
  Profile profile = Profile::kNative;
  const CanFrame f = frameFromBytes(in, profile);
  const std::size_t idx = decodeAnyBytes(data, size);
  fuzzCheck(idx == decodeAny(f, profile).index(), "decodeAnyBytes disagrees with decodeAny");
  checkIdempotent(f, Profile::kNative);
  checkIdempotent(f, Profile::kODrive);
  singleDecoders(f);
  return 0;
}
