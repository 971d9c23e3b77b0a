// CanFrame: the project's own classic-CAN frame (no Linux headers), plus the
// little-endian byte helpers every codec uses and the candump text form.
//
// A CanFrame is plain data. `dlc` is the number of valid bytes in `data`
// (0..8 for a well-formed frame); decoders must treat dlc > 8 as malformed,
// never read past data[7]. Conversion to/from Linux `struct can_frame` lives
// in the driver (onboard/drivers/can/linux_can.hpp), not here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"

namespace pecman::can {

inline constexpr std::uint32_t kMaxStandardId = 0x7FF;
inline constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFF;
inline constexpr std::uint8_t kMaxDlc = 8;

struct CanFrame {
  std::uint32_t id = 0;       ///< 11-bit (extended = false) or 29-bit identifier
  bool extended = false;      ///< 29-bit identifier (EFF)
  std::uint8_t dlc = 0;       ///< valid bytes in data
  std::array<std::uint8_t, 8> data{};

  /// True if id fits its format and dlc <= 8.
  bool wellFormed() const {
    return dlc <= kMaxDlc && id <= (extended ? kMaxExtendedId : kMaxStandardId);
  }
  friend bool operator==(const CanFrame& a, const CanFrame& b) {
    if (a.id != b.id || a.extended != b.extended || a.dlc != b.dlc) return false;
    const std::size_t n = a.dlc <= kMaxDlc ? a.dlc : kMaxDlc;
    return std::memcmp(a.data.data(), b.data.data(), n) == 0;
  }
};

/// Makes a standard-id frame with `dlc` bytes, all zero.
inline CanFrame makeFrame(std::uint32_t id, std::uint8_t dlc) {
  CanFrame f;
  f.id = id;
  f.dlc = dlc;
  return f;
}

// Little-endian field access. `at` + width must be <= 8 (callers check dlc).
inline void putU8(CanFrame& f, std::size_t at, std::uint8_t v) { f.data[at] = v; }
inline void putU16(CanFrame& f, std::size_t at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
inline void putU32(CanFrame& f, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void putI16(CanFrame& f, std::size_t at, std::int16_t v) {
  putU16(f, at, static_cast<std::uint16_t>(v));
}
inline void putI32(CanFrame& f, std::size_t at, std::int32_t v) {
  putU32(f, at, static_cast<std::uint32_t>(v));
}
inline void putF32(CanFrame& f, std::size_t at, float v) {
  std::uint32_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  putU32(f, at, u);
}
inline std::uint8_t getU8(const CanFrame& f, std::size_t at) { return f.data[at]; }
inline std::uint16_t getU16(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}
inline std::uint32_t getU32(const CanFrame& f, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v |= std::uint32_t{f.data[at + i]} << (8 * i);
  return v;
}
inline std::int16_t getI16(const CanFrame& f, std::size_t at) {
  return static_cast<std::int16_t>(getU16(f, at));
}
inline std::int32_t getI32(const CanFrame& f, std::size_t at) {
  return static_cast<std::int32_t>(getU32(f, at));
}
inline float getF32(const CanFrame& f, std::size_t at) {
  const std::uint32_t u = getU32(f, at);
  float v = 0.0f;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

/// Rounds `value / lsb` to the nearest integer and saturates to int16; NaN
/// gives 0. Used by the fixed-point encoders.
std::int16_t toFixed16(double value, double lsb);
/// Same for int32.
std::int32_t toFixed32(double value, double lsb);

/// candump -L payload form "123#DEADBEEF" (extended ids: 8 hex digits).
/// Allocates: for logs and tools, not for real-time paths.
std::string formatCandump(const CanFrame& f);
/// Parses "123#DEADBEEF" (the part after the interface name in a candump -L
/// line). Errors name the text and what was expected.
core::Result<CanFrame> parseCandump(std::string_view text);

}  // namespace pecman::can
