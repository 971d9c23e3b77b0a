// Plain header/time types and the pieces every conversion shares: stamps,
// headers, quaternion <-> yaw, planar poses, and validation helpers.
//
// Conventions for all conversions in shared/msg:
// - Incoming (`fromDds`) functions are pure and total: bad input returns an
//   Error whose message starts with the message type and names the field, e.g.
//   "PoseStamped: pose.orientation is not normalisable (norm 0)".
// - Outgoing (`to*Msg`) functions take the stamp as a value (no clock reads)
//   and return a Sample<T> that owns its memory.
// - Time is builtin_interfaces/Time {int32 sec, uint32 nanosec < 1e9}, the
//   same epoch as the caller's value (ROS uses CLOCK_REALTIME or sim time).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/msg/limits.hpp"
#include "shared/msg/types.hpp"

namespace pecman::msg {

using core::Result;

struct RosTime {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;  ///< 0..999'999'999
  friend bool operator==(const RosTime&, const RosTime&) = default;
};

/// std_msgs/Header. frame_id must not start with '/' (tf2 rule); "" allowed.
struct Header {
  RosTime stamp;
  std::string frame_id;
  friend bool operator==(const Header&, const Header&) = default;
};

template <class T>
struct Stamped {
  Header header;
  T value;
};

/// ns since the epoch -> Time. Error for negative values or beyond int32
/// seconds (year 2038).
Result<RosTime> rosTimeFromNanos(std::int64_t ns);
std::int64_t nanosFromRosTime(const RosTime& t);

/// Incoming header: nanosec < 1e9, frame_id within limits.max_string_length.
/// `msg` names the message type for errors ("OccupancyGrid").
Result<Header> headerFromDds(const idl::Header& h, std::string_view msg, const DecodeLimits& limits);
/// Outgoing header (allocates frame_id). Error for nanosec >= 1e9 or a
/// frame_id starting with '/'.
Result<void> headerToDds(const Header& h, std::string_view msg, idl::Header& out);

/// Yaw [rad] of a quaternion (projection onto the plane: roll/pitch are
/// dropped). Error if a component is non-finite or the norm is ~0 (e.g. the
/// all-zero quaternion of a sample whose w was never set to 1).
Result<double> yawFromQuaternion(const idl::Quaternion& q, std::string_view msg, std::string_view field);
/// Unit quaternion of a rotation by `yaw` about +z.
idl::Quaternion quaternionFromYaw(double yaw);

/// geometry_msgs/Pose -> Pose2 (z dropped). Position must be finite and
/// within limits.max_abs_coordinate; `field` is its path ("pose", "info.origin").
Result<core::Pose2> pose2FromDds(const idl::Pose& p, std::string_view msg, std::string_view field,
                                 const DecodeLimits& limits);
/// Pose2 -> geometry_msgs/Pose (z = 0). Error for non-finite values.
Result<idl::Pose> poseFromPose2(const core::Pose2& p, std::string_view msg, std::string_view field);

namespace detail {
/// "<msg>: <what>" helpers used by all conversions.
core::Error fieldError(std::string_view msg, std::string_view what);
/// Shortest round-trip text of a double ("0.1", "nan", "1e+300").
std::string num(double v);
/// Error unless v is finite and |v| <= bound.
Result<void> checkFinite(double v, double bound, std::string_view msg, std::string_view field);
/// Error if n > max ("<field> has <n> elements, limit <max>").
Result<void> checkCount(std::uint64_t n, std::uint64_t max, std::string_view msg, std::string_view field);
/// Copies a received string, error above limits.max_string_length.
Result<std::string> stringFromDds(const char* s, std::string_view msg, std::string_view field,
                                  const DecodeLimits& limits);
}  // namespace detail

}  // namespace pecman::msg
