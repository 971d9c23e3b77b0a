// decodeAny: one total entry point that classifies any frame of a profile.
//
// Never throws, never allocates, never reads past data[7], for any bit
// pattern of CanFrame (dlc 9..255, ids beyond 11 bits, extended frames).
// decodeAnyBytes is the libFuzzer-shaped variant over raw bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "shared/can/can_frame.hpp"
#include "shared/can/native_protocol.hpp"
#include "shared/can/odrive_cansimple.hpp"
#include "shared/core/result.hpp"

namespace pecman::can {

enum class Profile : std::uint8_t { kNative = 0, kODrive = 1 };

/// "pecman" (the project's own protocol) or "odrive" (CANSimple).
core::Result<Profile> parseProfile(std::string_view name);
const char* toString(Profile p);

/// Not a frame of the profile (unknown id, extended id, ...).
struct Unknown {};
/// A known id with the wrong length, or a frame that is not well formed.
/// `why` is a static string.
struct Malformed {
  const char* why = "";
};

using Decoded =
    std::variant<Unknown, Malformed, native::EStop, native::DriveControl, native::Fault,
                 native::WheelCommand, native::Encoder, native::WheelState, native::Heartbeat,
                 odrive::Heartbeat, odrive::Estop, odrive::SetAxisState, odrive::EncoderEstimates,
                 odrive::SetControllerMode, odrive::SetInputVel, odrive::ClearErrors>;

Decoded decodeAny(const CanFrame& f, Profile profile);

/// Fuzzer entry: bytes[0] & 1 selects the profile, bytes[1..4] the id (LE,
/// bit 31 = extended), bytes[5] the dlc (any value), then up to 8 data bytes
/// (missing bytes are zero). Returns the index of the decoded alternative.
std::size_t decodeAnyBytes(const std::uint8_t* bytes, std::size_t size);

}  // namespace pecman::can
