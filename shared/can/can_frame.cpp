#include "shared/can/can_frame.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace pecman::can {
namespace {

template <class Int>
Int toFixed(double value, double lsb) {
  if (!std::isfinite(value / lsb)) {
    if (std::isnan(value)) return 0;
    return value > 0 ? std::numeric_limits<Int>::max() : std::numeric_limits<Int>::min();
  }
  const double r = std::round(value / lsb);
  if (r >= static_cast<double>(std::numeric_limits<Int>::max())) {
    return std::numeric_limits<Int>::max();
  }
  if (r <= static_cast<double>(std::numeric_limits<Int>::min())) {
    return std::numeric_limits<Int>::min();
  }
  return static_cast<Int>(r);
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::int16_t toFixed16(double value, double lsb) { return toFixed<std::int16_t>(value, lsb); }
std::int32_t toFixed32(double value, double lsb) { return toFixed<std::int32_t>(value, lsb); }

std::string formatCandump(const CanFrame& f) {
  char buf[40];
  int n = std::snprintf(buf, sizeof buf, f.extended ? "%08X#" : "%03X#", f.id);
  const std::size_t len = f.dlc <= kMaxDlc ? f.dlc : kMaxDlc;
  for (std::size_t i = 0; i < len && n > 0; ++i) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%02X", f.data[i]);
  }
  return std::string(buf);
}

core::Result<CanFrame> parseCandump(std::string_view text) {
  const auto bad = [&](const char* what) {
    return core::makeError("candump frame '" + std::string(text) + "': " + what);
  };
  const auto hash = text.find('#');
  if (hash == std::string_view::npos) return bad("expected ID#DATA");
  const std::string_view id_text = text.substr(0, hash);
  const std::string_view data_text = text.substr(hash + 1);
  if (id_text.size() != 3 && id_text.size() != 8) {
    return bad("expected a 3-digit (standard) or 8-digit (extended) hex id");
  }
  CanFrame f;
  f.extended = id_text.size() == 8;
  for (char c : id_text) {
    const int v = hexValue(c);
    if (v < 0) return bad("id is not hexadecimal");
    f.id = (f.id << 4) | static_cast<std::uint32_t>(v);
  }
  if (!f.extended && f.id > kMaxStandardId) return bad("standard id above 0x7FF");
  if (f.extended && f.id > kMaxExtendedId) return bad("extended id above 0x1FFFFFFF");
  if (!data_text.empty() && data_text[0] == 'R') return bad("remote frames are not supported");
  if (data_text.size() % 2 != 0 || data_text.size() > 16) {
    return bad("expected 0 to 8 data bytes as pairs of hex digits");
  }
  f.dlc = static_cast<std::uint8_t>(data_text.size() / 2);
  for (std::size_t i = 0; i < f.dlc; ++i) {
    const int hi = hexValue(data_text[2 * i]);
    const int lo = hexValue(data_text[2 * i + 1]);
    if (hi < 0 || lo < 0) return bad("data is not hexadecimal");
    f.data[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return f;
}

}  // namespace pecman::can
