#include "shared/msg/convert_nav.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pecman::msg {

using detail::checkCount;
using detail::checkFinite;
using detail::fieldError;
using detail::num;

namespace {

constexpr const char* kGrid = "OccupancyGrid";
constexpr const char* kPose = "PoseStamped";
constexpr const char* kPath = "Path";
constexpr const char* kTwist = "Twist";

Result<void> checkGridInfo(const idl::OccupancyGrid& m, const DecodeLimits& limits) {
  const double res = static_cast<double>(m.info.resolution);
  if (!std::isfinite(res) || res < limits.min_resolution || res > limits.max_resolution) {
    return fieldError(kGrid, "info.resolution = " + num(res) + " m/cell is outside [" + num(limits.min_resolution) +
                                 ", " + num(limits.max_resolution) + "]");
  }
  // 64-bit product: two uint32 factors cannot overflow it.
  const std::uint64_t cells = std::uint64_t{m.info.width} * std::uint64_t{m.info.height};
  if (cells > limits.max_grid_cells) {
    return fieldError(kGrid, "info.width*info.height = " + std::to_string(m.info.width) + "*" +
                                 std::to_string(m.info.height) + " = " + std::to_string(cells) +
                                 " cells exceeds the limit " + std::to_string(limits.max_grid_cells));
  }
  if (std::uint64_t{m.data._length} != cells) {
    return fieldError(kGrid, "data has " + std::to_string(m.data._length) + " cells but width*height = " +
                                 std::to_string(cells));
  }
  if (m.data._length > 0 && m.data._buffer == nullptr) return fieldError(kGrid, "data buffer is null");
  return {};
}

}  // namespace

Result<Stamped<core::OccupancyGrid>> fromDds(const idl::OccupancyGrid& m, const DecodeLimits& limits) {
  auto header = headerFromDds(m.header, kGrid, limits);
  if (!header) return header.error();
  if (auto r = checkGridInfo(m, limits); !r) return r.error();
  auto origin = pose2FromDds(m.info.origin, kGrid, "info.origin", limits);
  if (!origin) return origin.error();
  const std::int8_t* cells = m.data._buffer;
  for (std::uint32_t i = 0; i < m.data._length; ++i) {
    if (cells[i] < -1 || cells[i] > 100) {
      return fieldError(kGrid, "data[" + std::to_string(i) + "] = " + std::to_string(int{cells[i]}) +
                                   " (must be -1 unknown or 0..100)");
    }
  }
  Stamped<core::OccupancyGrid> out{std::move(*header), {}};
  out.value.width = m.info.width;
  out.value.height = m.info.height;
  out.value.resolution = static_cast<double>(m.info.resolution);
  out.value.origin = *origin;
  out.value.data.assign(cells, cells + m.data._length);
  return out;
}

Result<Sample<idl::OccupancyGrid>> toOccupancyGridMsg(const core::OccupancyGrid& grid, const Header& header) {
  const std::uint64_t cells = std::uint64_t{grid.width} * std::uint64_t{grid.height};
  if (grid.data.size() != cells) {
    return fieldError(kGrid, "data has " + std::to_string(grid.data.size()) + " cells but width*height = " +
                                 std::to_string(cells));
  }
  if (cells > UINT32_MAX) return fieldError(kGrid, "width*height = " + std::to_string(cells) + " exceeds uint32");
  if (!std::isfinite(grid.resolution) || !(grid.resolution > 0.0)) {
    return fieldError(kGrid, "info.resolution = " + num(grid.resolution) + " (must be finite and > 0)");
  }
  auto origin = poseFromPose2(grid.origin, kGrid, "info.origin");
  if (!origin) return origin.error();
  Sample<idl::OccupancyGrid> s;
  if (auto r = headerToDds(header, kGrid, s->header); !r) return r.error();
  s->info.map_load_time = s->header.stamp;
  s->info.resolution = static_cast<float>(grid.resolution);
  s->info.width = grid.width;
  s->info.height = grid.height;
  s->info.origin = *origin;
  std::int8_t* data = detail::ddsSequence(s->data, static_cast<std::uint32_t>(cells));
  if (cells > 0) std::copy(grid.data.begin(), grid.data.end(), data);
  return s;
}

Result<Stamped<core::Pose2>> fromDds(const idl::PoseStamped& m, const DecodeLimits& limits) {
  auto header = headerFromDds(m.header, kPose, limits);
  if (!header) return header.error();
  auto pose = pose2FromDds(m.pose, kPose, "pose", limits);
  if (!pose) return pose.error();
  return Stamped<core::Pose2>{std::move(*header), *pose};
}

Result<Sample<idl::PoseStamped>> toPoseStampedMsg(const core::Pose2& pose, const Header& header) {
  auto p = poseFromPose2(pose, kPose, "pose");
  if (!p) return p.error();
  Sample<idl::PoseStamped> s;
  if (auto r = headerToDds(header, kPose, s->header); !r) return r.error();
  s->pose = *p;
  return s;
}

Result<Stamped<std::vector<core::Vec2>>> fromDds(const idl::Path& m, const DecodeLimits& limits) {
  auto header = headerFromDds(m.header, kPath, limits);
  if (!header) return header.error();
  if (auto r = checkCount(m.poses._length, limits.max_path_poses, kPath, "poses"); !r) return r.error();
  if (m.poses._length > 0 && m.poses._buffer == nullptr) return fieldError(kPath, "poses buffer is null");
  Stamped<std::vector<core::Vec2>> out{std::move(*header), {}};
  out.value.reserve(m.poses._length);
  for (std::uint32_t i = 0; i < m.poses._length; ++i) {
    const idl::Point& p = m.poses._buffer[i].pose.position;
    const std::string field = "poses[" + std::to_string(i) + "].pose.position";
    if (auto r = checkFinite(p.x, limits.max_abs_coordinate, kPath, field + ".x"); !r) return r.error();
    if (auto r = checkFinite(p.y, limits.max_abs_coordinate, kPath, field + ".y"); !r) return r.error();
    out.value.emplace_back(p.x, p.y);
  }
  return out;
}

Result<Sample<idl::Path>> toPathMsg(std::span<const core::Vec2> points, const Header& header) {
  if (points.size() > UINT32_MAX) return fieldError(kPath, "too many poses for a uint32 sequence");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!core::isFinite(points[i])) {
      return fieldError(kPath, "point " + std::to_string(i) + " = (" + num(points[i].x()) + ", " +
                                   num(points[i].y()) + ") is not finite");
    }
  }
  Sample<idl::Path> s;
  if (auto r = headerToDds(header, kPath, s->header); !r) return r.error();
  const auto n = static_cast<std::uint32_t>(points.size());
  idl::PoseStamped* poses = detail::ddsSequence(s->poses, n);
  double yaw = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (i + 1 < n) {
      const core::Vec2 d = points[i + 1] - points[i];
      if (d.squaredNorm() > 0.0) yaw = std::atan2(d.y(), d.x());
    }
    if (auto r = headerToDds(header, kPath, poses[i].header); !r) return r.error();
    poses[i].pose = idl::Pose{idl::Point{points[i].x(), points[i].y(), 0.0}, quaternionFromYaw(yaw)};
  }
  return s;
}

Result<core::Twist2> fromDds(const idl::Twist& m, const DecodeLimits& limits) {
  const double all[6] = {m.linear.x, m.linear.y, m.linear.z, m.angular.x, m.angular.y, m.angular.z};
  const char* names[6] = {"linear.x", "linear.y", "linear.z", "angular.x", "angular.y", "angular.z"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(all[i])) return fieldError(kTwist, std::string(names[i]) + " is " + num(all[i]) + " (must be finite)");
  }
  if (auto r = checkFinite(m.linear.x, limits.max_abs_speed, kTwist, "linear.x"); !r) return r.error();
  if (auto r = checkFinite(m.angular.z, limits.max_abs_speed, kTwist, "angular.z"); !r) return r.error();
  return core::Twist2{m.linear.x, m.angular.z};
}

Result<Sample<idl::Twist>> toTwistMsg(const core::Twist2& twist) {
  if (!std::isfinite(twist.v) || !std::isfinite(twist.w)) {
    return fieldError(kTwist, "(v " + num(twist.v) + ", w " + num(twist.w) + ") is not finite");
  }
  Sample<idl::Twist> s;
  s->linear.x = twist.v;
  s->angular.z = twist.w;
  return s;
}

bool fromDds(const idl::Bool& m) { return m.data; }

Sample<idl::Bool> toBoolMsg(bool value) {
  Sample<idl::Bool> s;
  s->data = value;
  return s;
}

}  // namespace pecman::msg
