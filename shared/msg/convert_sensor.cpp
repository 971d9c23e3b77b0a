#include "shared/msg/convert_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pecman::msg {

using detail::checkCount;
using detail::fieldError;
using detail::num;

namespace {

constexpr const char* kScan = "LaserScan";

Result<void> checkScanGeometry(const idl::LaserScan& m) {
  const std::pair<const char*, float> angles[3] = {
      {"angle_min", m.angle_min}, {"angle_max", m.angle_max}, {"angle_increment", m.angle_increment}};
  for (const auto& [name, v] : angles) {
    if (!std::isfinite(v)) return fieldError(kScan, std::string(name) + " is " + num(double{v}) + " (must be finite)");
  }
  if (m.angle_increment == 0.0f && m.ranges._length > 1) {
    return fieldError(kScan, "angle_increment is 0 with " + std::to_string(m.ranges._length) + " ranges");
  }
  if (!std::isfinite(m.range_min) || m.range_min < 0.0f) {
    return fieldError(kScan, "range_min = " + num(double{m.range_min}) + " (must be finite and >= 0)");
  }
  if (!std::isfinite(m.range_max) || !(m.range_max > m.range_min)) {
    return fieldError(kScan, "range_max = " + num(double{m.range_max}) + " (must be finite and > range_min " +
                                 num(double{m.range_min}) + ")");
  }
  return {};
}

}  // namespace

Result<Stamped<core::LaserScan>> fromDds(const idl::LaserScan& m, const DecodeLimits& limits) {
  auto header = headerFromDds(m.header, kScan, limits);
  if (!header) return header.error();
  if (auto r = checkScanGeometry(m); !r) return r.error();
  if (auto r = checkCount(m.ranges._length, limits.max_scan_ranges, kScan, "ranges"); !r) return r.error();
  if (m.intensities._length != 0 && m.intensities._length != m.ranges._length) {
    return fieldError(kScan, "intensities has " + std::to_string(m.intensities._length) + " values but ranges has " +
                                 std::to_string(m.ranges._length) + " (must be 0 or equal)");
  }
  if (m.ranges._length > 0 && m.ranges._buffer == nullptr) return fieldError(kScan, "ranges buffer is null");
  Stamped<core::LaserScan> out{std::move(*header), {}};
  out.value.angle_min = double{m.angle_min};
  out.value.angle_increment = double{m.angle_increment};
  out.value.range_min = double{m.range_min};
  out.value.range_max = double{m.range_max};
  out.value.ranges.assign(m.ranges._buffer, m.ranges._buffer + m.ranges._length);
  return out;
}

Result<Sample<idl::LaserScan>> toLaserScanMsg(const core::LaserScan& scan, const Header& header,
                                              const ScanTiming& timing) {
  const double vals[6] = {scan.angle_min,        scan.angle_increment, scan.range_min,
                          scan.range_max,        timing.time_increment, timing.scan_time};
  const char* names[6] = {"angle_min", "angle_increment", "range_min", "range_max", "time_increment", "scan_time"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(vals[i]) || std::fabs(vals[i]) > double{std::numeric_limits<float>::max()}) {
      return fieldError(kScan, std::string(names[i]) + " = " + num(vals[i]) + " (must be a finite float32)");
    }
  }
  if (scan.ranges.size() > UINT32_MAX) return fieldError(kScan, "too many ranges for a uint32 sequence");
  Sample<idl::LaserScan> s;
  if (auto r = headerToDds(header, kScan, s->header); !r) return r.error();
  const auto n = static_cast<std::uint32_t>(scan.ranges.size());
  const double span = n > 0 ? static_cast<double>(n - 1) * scan.angle_increment : 0.0;
  s->angle_min = static_cast<float>(scan.angle_min);
  s->angle_max = static_cast<float>(scan.angle_min + span);
  s->angle_increment = static_cast<float>(scan.angle_increment);
  s->time_increment = static_cast<float>(timing.time_increment);
  s->scan_time = static_cast<float>(timing.scan_time);
  s->range_min = static_cast<float>(scan.range_min);
  s->range_max = static_cast<float>(scan.range_max);
  float* ranges = detail::ddsSequence(s->ranges, n);
  if (n > 0) std::copy(scan.ranges.begin(), scan.ranges.end(), ranges);
  return s;
}

}  // namespace pecman::msg
