#include "onboard/core/stop_zone.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pecman::onboard {

core::Result<void> StopZoneParams::validate() const {
  const struct {
    const char* name;
    double v;
  } fields[] = {{"front", front}, {"length", length}, {"width", width},
                {"time_headway", time_headway}, {"predict_time", predict_time}};
  for (const auto& f : fields) {
    if (!std::isfinite(f.v) || f.v < 0.0) {
      return core::makeError(std::string("stop_zone.") + f.name + " = " + std::to_string(f.v) +
                             ": expected a finite value >= 0");
    }
  }
  if (!(width > 0.0)) return core::makeError("stop_zone.width = 0: expected a width > 0 [m]");
  if (min_points == 0) return core::makeError("stop_zone.min_points = 0: expected >= 1");
  return {};
}

double stopZoneReach(const StopZoneParams& p, double v) {
  const double fwd = std::isfinite(v) && v > 0.0 ? v : 0.0;
  return p.front + p.length + fwd * p.time_headway;
}

std::uint32_t scanPointsInStopZone(const core::LaserScan& scan, const core::Pose2& sensor,
                                   double v, const StopZoneParams& p) {
  const double reach = stopZoneReach(p, v);
  const double half = 0.5 * p.width;
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const core::Vec2 q = sensor.apply(core::Vec2(r * std::cos(a), r * std::sin(a)));
    if (q.x() >= p.front && q.x() <= reach && std::abs(q.y()) <= half) ++n;
  }
  return n;
}

ZoneOccupancy obstacleZoneOccupancy(std::span<const core::TrackedObstacle> obstacles,
                                    const core::Pose2& robot, double v, const StopZoneParams& p) {
  const core::Pose2 inv = robot.inverse();
  const core::Box zone{core::Vec2(p.front, -0.5 * p.width),
                       core::Vec2(stopZoneReach(p, v), 0.5 * p.width)};
  const auto overlaps = [&zone](const core::Vec2& c, double radius) {
    const core::Vec2 nearest(std::clamp(c.x(), zone.min.x(), zone.max.x()),
                             std::clamp(c.y(), zone.min.y(), zone.max.y()));
    return (c - nearest).norm() <= std::max(radius, 0.0);
  };
  // Predicted positions (base frame) at these fractions of predict_time:
  // steps of at most ~0.2 s at 1.5 m/s keep a disc of 0.15 m from slipping
  // between two samples across a zone corner.
  constexpr double kSteps[] = {0.25, 0.5, 0.75, 1.0};
  const bool predict = std::isfinite(v) && v > 0.0 && p.predict_time > 0.0;
  ZoneOccupancy z;
  for (const core::TrackedObstacle& o : obstacles) {
    if (!core::isFinite(o.pos) || !std::isfinite(o.radius)) continue;
    const core::Vec2 c = inv.apply(o.pos);
    bool in = overlaps(c, o.radius);
    if (!in && predict && core::isFinite(o.vel)) {
      const core::Vec2 d = core::Pose2{0.0, 0.0, inv.yaw}.apply(o.vel) * p.predict_time;
      for (double k : kSteps) in = in || overlaps(c + d * k, o.radius);
    }
    if (in) {
      z.occupied = true;
      if (c.x() < 0.0) z.behind = true;
    }
  }
  return z;
}

bool obstacleInStopZone(std::span<const core::TrackedObstacle> obstacles, const core::Pose2& robot,
                        double v, const StopZoneParams& p) {
  return obstacleZoneOccupancy(obstacles, robot, v, p).occupied;
}

bool zoneStopAllows(const core::Twist2& cmd, bool obstacle_behind) {
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) return false;
  if (cmd.v > 0.0) return false;
  return cmd.v == 0.0 || !obstacle_behind;
}

}  // namespace pecman::onboard
