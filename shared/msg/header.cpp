#include "shared/msg/header.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "shared/msg/sample.hpp"

namespace pecman::msg {

namespace detail {

core::Error fieldError(std::string_view msg, std::string_view what) {
  std::string m(msg);
  m += ": ";
  m += what;
  return core::makeError(std::move(m));
}

std::string num(double v) {
  char buf[64];
  if (!std::isfinite(v)) {
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  // Plain decimals for everyday magnitudes ("2000000", "0.05"), else %g;
  // in both cases the fewest digits that read back as v.
  const double a = std::fabs(v);
  const bool fixed = a == 0.0 || (a >= 1e-4 && a < 1e15);
  for (int prec = fixed ? 0 : 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, fixed ? "%.*f" : "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Result<void> checkFinite(double v, double bound, std::string_view msg, std::string_view field) {
  if (!std::isfinite(v)) return fieldError(msg, std::string(field) + " is " + num(v) + " (must be finite)");
  if (std::fabs(v) > bound) {
    return fieldError(msg, std::string(field) + " = " + num(v) + " exceeds the limit +-" + num(bound));
  }
  return {};
}

Result<void> checkCount(std::uint64_t n, std::uint64_t max, std::string_view msg, std::string_view field) {
  if (n > max) {
    return fieldError(msg, std::string(field) + " has " + std::to_string(n) + " elements, limit " +
                               std::to_string(max));
  }
  return {};
}

Result<std::string> stringFromDds(const char* s, std::string_view msg, std::string_view field,
                                  const DecodeLimits& limits) {
  const std::string_view v = view(s);
  if (v.size() > limits.max_string_length) {
    return fieldError(msg, std::string(field) + " is " + std::to_string(v.size()) + " bytes long, limit " +
                               std::to_string(limits.max_string_length));
  }
  return std::string(v);
}

}  // namespace detail

using detail::fieldError;
using detail::num;

Result<RosTime> rosTimeFromNanos(std::int64_t ns) {
  constexpr std::int64_t kPerSec = 1'000'000'000;
  if (ns < 0) return core::makeError("stamp: " + std::to_string(ns) + " ns is negative");
  const std::int64_t sec = ns / kPerSec;
  if (sec > std::numeric_limits<std::int32_t>::max()) {
    return core::makeError("stamp: " + std::to_string(ns) + " ns is beyond int32 seconds (2038)");
  }
  return RosTime{static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(ns % kPerSec)};
}

std::int64_t nanosFromRosTime(const RosTime& t) {
  return std::int64_t{t.sec} * 1'000'000'000 + std::int64_t{t.nanosec};
}

Result<Header> headerFromDds(const idl::Header& h, std::string_view msg, const DecodeLimits& limits) {
  if (h.stamp.nanosec >= 1'000'000'000u) {
    return fieldError(msg, "header.stamp.nanosec = " + std::to_string(h.stamp.nanosec) + " (must be < 1e9)");
  }
  auto frame = detail::stringFromDds(h.frame_id, msg, "header.frame_id", limits);
  if (!frame) return frame.error();
  return Header{RosTime{h.stamp.sec, h.stamp.nanosec}, std::move(*frame)};
}

Result<void> headerToDds(const Header& h, std::string_view msg, idl::Header& out) {
  if (h.stamp.nanosec >= 1'000'000'000u) {
    return fieldError(msg, "header.stamp.nanosec = " + std::to_string(h.stamp.nanosec) + " (must be < 1e9)");
  }
  if (!h.frame_id.empty() && h.frame_id.front() == '/') {
    return fieldError(msg, "header.frame_id '" + h.frame_id + "' starts with '/' (tf2 rejects it)");
  }
  out.stamp.sec = h.stamp.sec;
  out.stamp.nanosec = h.stamp.nanosec;
  out.frame_id = detail::ddsString(h.frame_id);
  return {};
}

Result<double> yawFromQuaternion(const idl::Quaternion& q, std::string_view msg, std::string_view field) {
  const std::string f(field);
  const double c[4] = {q.x, q.y, q.z, q.w};
  for (double v : c) {
    if (!std::isfinite(v)) return fieldError(msg, f + " has a non-finite component (" + num(v) + ")");
  }
  const double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(n2 > 1e-12) || !std::isfinite(n2)) {
    return fieldError(msg, f + " is not normalisable (norm " + num(std::sqrt(n2)) + ")");
  }
  const double s = 1.0 / std::sqrt(n2);
  const double x = q.x * s, y = q.y * s, z = q.z * s, w = q.w * s;
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

idl::Quaternion quaternionFromYaw(double yaw) {
  return idl::Quaternion{0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

Result<core::Pose2> pose2FromDds(const idl::Pose& p, std::string_view msg, std::string_view field,
                                 const DecodeLimits& limits) {
  const std::string f(field);
  if (auto r = detail::checkFinite(p.position.x, limits.max_abs_coordinate, msg, f + ".position.x"); !r) {
    return r.error();
  }
  if (auto r = detail::checkFinite(p.position.y, limits.max_abs_coordinate, msg, f + ".position.y"); !r) {
    return r.error();
  }
  auto yaw = yawFromQuaternion(p.orientation, msg, f + ".orientation");
  if (!yaw) return yaw.error();
  return core::Pose2{p.position.x, p.position.y, *yaw};
}

Result<idl::Pose> poseFromPose2(const core::Pose2& p, std::string_view msg, std::string_view field) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
    return fieldError(msg, std::string(field) + " = (" + num(p.x) + ", " + num(p.y) + ", yaw " + num(p.yaw) +
                               ") is not finite");
  }
  return idl::Pose{idl::Point{p.x, p.y, 0.0}, quaternionFromYaw(p.yaw)};
}

}  // namespace pecman::msg
