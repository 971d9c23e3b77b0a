// ByteReader: turns fuzz bytes into typed values, front to back. Reading past
// the end gives zeros (so every input is a complete value). Not thread-safe.
//
// Numbers: number()/real() spend a tag byte so that special values (NaN,
// +-inf, 1e300, -0) and small "plausible" values are as likely as raw bit
// patterns; a fuzzer rarely finds 1.5 from random bits, and the code under
// test has different paths for each class.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

namespace pecman::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t remaining() const { return size_ - pos_; }

  std::uint8_t u8() { return pos_ < size_ ? data_[pos_++] : std::uint8_t{0}; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint32_t u32() { return std::uint32_t{u16()} | std::uint32_t{u16()} << 16; }
  std::uint64_t u64() { return std::uint64_t{u32()} | std::uint64_t{u32()} << 32; }
  bool boolean() { return (u8() & 1u) != 0; }

  /// A double: raw bits, NaN, +-inf, +-1e300, -0.0, or a small value k/64.
  double number() {
    switch (u8() % 8) {
      case 0: {
        const std::uint64_t bits = u64();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        return v;
      }
      case 1: return std::numeric_limits<double>::quiet_NaN();
      case 2: return std::numeric_limits<double>::infinity();
      case 3: return -std::numeric_limits<double>::infinity();
      case 4: return (u8() & 1u) != 0 ? 1e300 : -1e300;
      case 5: return -0.0;
      default: return static_cast<std::int16_t>(u16()) / 64.0;
    }
  }
  /// A float, drawn like number().
  float real() {
    if ((u8() & 3u) == 0) {
      const std::uint32_t bits = u32();
      float v = 0.0f;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    const double d = number();
    if (std::isnan(d) || std::abs(d) <= 3.0e38) return static_cast<float>(d);
    return d > 0 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
  }

  /// Up to `n` raw bytes (fewer when the input runs out).
  std::string_view bytes(std::size_t n) {
    n = std::min(n, remaining());
    std::string_view v(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return v;
  }
  /// A string of length (u16 % (max_len + 1)), bytes as given (NULs included).
  std::string text(std::size_t max_len) {
    const std::size_t n = u16() % (max_len + 1);
    return std::string(bytes(n));
  }
  /// The rest of the input.
  std::string_view rest() { return bytes(remaining()); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace pecman::fuzz
