#include "onboard/app/convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <string>

#include "onboard/app/slots.hpp"
#include "shared/msg/convert_nav.hpp"

namespace pecman::onboard::app {
namespace {

constexpr double kMaxCoordinate = 1e6;  // [m], as msg::DecodeLimits

core::Error fieldError(const char* msg, const std::string& what) {
  return core::makeError(std::string(msg) + ": " + what);
}

core::Result<void> checkFrame(const char* msg, const char* frame_id, std::string_view want) {
  const std::string_view got = msg::detail::view(frame_id);
  if (got == want) return {};
  return fieldError(msg, "header.frame_id = '" + std::string(got) + "', expected '" +
                             std::string(want) + "'");
}

bool finiteCoord(double v) { return std::isfinite(v) && std::abs(v) <= kMaxCoordinate; }

}  // namespace


core::Result<void> planFromDds(const msg::idl::Path& m, std::string_view frame,
                               std::vector<core::Vec2>& out) {
  if (auto f = checkFrame("Path", m.header.frame_id, frame); !f) return f;
  const std::uint32_t n = m.poses._length;
  if (n > out.capacity()) {
    return fieldError("Path", "poses has " + std::to_string(n) + " elements, limit " +
                                  std::to_string(out.capacity()) + " (follower.path_capacity)");
  }
  if (n > 0 && m.poses._buffer == nullptr) return fieldError("Path", "poses buffer is null");
  out.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto& p = m.poses._buffer[i].pose.position;
    if (!finiteCoord(p.x) || !finiteCoord(p.y)) {
      return fieldError("Path", "poses[" + std::to_string(i) + "].pose.position is not finite "
                                "or beyond 1e6 m");
    }
    out.emplace_back(p.x, p.y);  // within the reserved capacity: no allocation
  }
  return {};
}

core::Result<void> scanFromDds(const msg::idl::LaserScan& m, std::string_view frame,
                               core::LaserScan& out) {
  if (auto f = checkFrame("LaserScan", m.header.frame_id, frame); !f) return f;
  const std::uint32_t n = m.ranges._length;
  if (n > out.ranges.capacity()) {
    return fieldError("LaserScan", "ranges has " + std::to_string(n) + " elements, limit " +
                                       std::to_string(out.ranges.capacity()) +
                                       " (perception.max_scan_ranges)");
  }
  if (n > 0 && m.ranges._buffer == nullptr) return fieldError("LaserScan", "ranges buffer is null");
  if (!std::isfinite(m.angle_min) || !std::isfinite(m.angle_increment) ||
      (n > 1 && m.angle_increment == 0.0f)) {
    return fieldError("LaserScan", "angle_min/angle_increment not finite (or increment 0)");
  }
  if (!std::isfinite(m.range_min) || m.range_min < 0.0f || !std::isfinite(m.range_max) ||
      !(m.range_max > m.range_min)) {
    return fieldError("LaserScan", "range_min/range_max: expected 0 <= range_min < range_max");
  }
  out.angle_min = m.angle_min;
  out.angle_increment = m.angle_increment;
  out.range_min = m.range_min;
  out.range_max = m.range_max;
  out.ranges.resize(n);  // within capacity: no allocation
  if (n > 0) std::memcpy(out.ranges.data(), m.ranges._buffer, sizeof(float) * n);
  return {};
}

core::Result<core::Pose2> poseFromDds(const msg::idl::PoseStamped& m, std::string_view frame) {
  if (auto f = checkFrame("PoseStamped", m.header.frame_id, frame); !f) return f.error();
  auto p = msg::pose2FromDds(m.pose, "PoseStamped", "pose", msg::DecodeLimits{});
  if (!p) return p.error();
  return *p;
}

core::Result<core::CoordCommand> coordFromDds(const msg::idl::CoordCommand& m, std::string_view robot,
                                              std::string_view frame) {
  const std::string_view to = msg::detail::view(m.robot);
  if (!to.empty() && to != robot) {
    return fieldError("CoordCommand", "robot = '" + std::string(to) + "', this is '" +
                                          std::string(robot) + "'");
  }
  if (auto f = checkFrame("CoordCommand", m.header.frame_id, frame); !f) return f.error();
  if (m.mode > static_cast<std::uint8_t>(core::CoordMode::kHold)) {
    return fieldError("CoordCommand", "mode = " + std::to_string(m.mode) + ", expected 0..4");
  }
  if (!finiteCoord(m.target.x) || !finiteCoord(m.target.y)) {
    return fieldError("CoordCommand", "target is not finite or beyond 1e6 m");
  }
  if (!std::isfinite(m.max_speed) || m.max_speed < 0.0 || m.max_speed > 100.0) {
    return fieldError("CoordCommand", "max_speed = " + std::to_string(m.max_speed) +
                                          ", expected 0..100 m/s");
  }
  core::CoordCommand c;
  c.mode = static_cast<core::CoordMode>(m.mode);
  c.target = core::Vec2(m.target.x, m.target.y);
  c.max_speed = m.max_speed;
  c.king = m.king;
  return c;
}

msg::RosTime realtimeStamp() {
  timespec ts;
  ::clock_gettime(CLOCK_REALTIME, &ts);
  msg::RosTime t;
  t.sec = static_cast<std::int32_t>(ts.tv_sec);
  t.nanosec = static_cast<std::uint32_t>(ts.tv_nsec);
  return t;
}

ObstacleMsg::ObstacleMsg(std::uint32_t capacity, std::string_view frame) : capacity_(capacity) {
  s_->header.frame_id = msg::detail::ddsString(frame);
  msg::detail::ddsSequence(s_->obstacles, capacity);
  s_->obstacles._length = 0;
}

const msg::idl::ObstacleArray& ObstacleMsg::fill(std::span<const core::TrackedObstacle> obs,
                                                 msg::RosTime stamp) {
  s_->header.stamp.sec = stamp.sec;
  s_->header.stamp.nanosec = stamp.nanosec;
  const std::uint32_t n = static_cast<std::uint32_t>(std::min<std::size_t>(obs.size(), capacity_));
  for (std::uint32_t i = 0; i < n; ++i) {
    msg::idl::Obstacle& o = s_->obstacles._buffer[i];
    o.id = obs[i].id;
    o.position = msg::idl::Point{obs[i].pos.x(), obs[i].pos.y(), 0.0};
    o.velocity = msg::idl::Vector3{obs[i].vel.x(), obs[i].vel.y(), 0.0};
    o.radius = obs[i].radius;
  }
  s_->obstacles._length = n;
  return *s_;
}

HeartbeatMsg::HeartbeatMsg(std::string_view sender) {
  s_->header.frame_id = msg::detail::ddsString("");
  s_->sender = msg::detail::ddsString(sender);
}

const msg::idl::Heartbeat& HeartbeatMsg::fill(std::uint64_t seq, std::uint8_t state, msg::RosTime stamp) {
  s_->header.stamp.sec = stamp.sec;
  s_->header.stamp.nanosec = stamp.nanosec;
  s_->seq = seq;
  s_->state = state;
  return *s_;
}

EstopStateMsg::EstopStateMsg(std::string_view frame) {
  s_->header.frame_id = msg::detail::ddsString(frame);
  s_->reason = static_cast<char*>(msg::detail::ddsAllocZeroed(kTextCapacity + 1));
}

const msg::idl::EstopState& EstopStateMsg::fill(const EStopState& st, msg::RosTime stamp) {
  s_->header.stamp.sec = stamp.sec;
  s_->header.stamp.nanosec = stamp.nanosec;
  // A controlled, non-latching stop (stopping) is published as active and
  // unlatched, like "waiting for inputs": the robot is (coming to) a stop.
  s_->active = st.active || st.stopping != 0;
  s_->reasons = (st.reasons | st.stopping) & kReasonAll;
  const std::size_t n = std::min(kTextCapacity, ::strnlen(st.text.data(), st.text.size()));
  std::memcpy(s_->reason, st.text.data(), n);
  s_->reason[n] = '\0';
  return *s_;
}

const char* toString(ResetResult r) {
  switch (r) {
    case ResetResult::kNone: return "none";
    case ResetResult::kPending: return "pending";
    case ResetResult::kDone: return "done";
    case ResetResult::kNotLatched: return "not latched";
    case ResetResult::kExpired: return "expired";
  }
  return "?";
}

}  // namespace pecman::onboard::app
