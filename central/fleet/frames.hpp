// Frames: the rigid transform T_i between robot i's SLAM frame "<robot>/map"
// and the shared planning frame "map" (PECMAN "Map alignment": set from the
// known deployment geometry, config robots[i].transform {x, y, yaw}).
//
//   p_map = T_i * p_robot          (toShared)
//   p_robot = T_i^-1 * p_map       (toRobot)
// Everything the server receives from robot i (pose, map, obstacles) is moved
// into "map"; everything it sends robot i (plan, coord targets) is moved back
// into "<robot>/map". Pure, header-only; units metres and radians.
#pragma once

#include <span>
#include <vector>

#include "shared/core/fleet_types.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"

namespace pecman::fleet {

class FrameTransform {
 public:
  FrameTransform() = default;
  explicit FrameTransform(const core::Pose2& robot_in_shared)
      : t_(robot_in_shared), inv_(robot_in_shared.inverse()) {}

  const core::Pose2& pose() const { return t_; }

  core::Vec2 toShared(const core::Vec2& p) const { return t_.apply(p); }
  core::Pose2 toShared(const core::Pose2& p) const { return t_.compose(p); }
  /// Directions (velocities) rotate only.
  core::Vec2 vectorToShared(const core::Vec2& v) const { return rotate(v, t_.yaw); }
  core::TrackedObstacle toShared(const core::TrackedObstacle& o) const {
    return core::TrackedObstacle{o.id, toShared(o.pos), vectorToShared(o.vel), o.radius};
  }

  core::Vec2 toRobot(const core::Vec2& p) const { return inv_.apply(p); }
  core::Pose2 toRobot(const core::Pose2& p) const { return inv_.compose(p); }
  void toRobot(std::span<const core::Vec2> in, std::vector<core::Vec2>& out) const {
    out.clear();
    out.reserve(in.size());
    for (const auto& p : in) out.push_back(toRobot(p));
  }

 private:
  static core::Vec2 rotate(const core::Vec2& v, double yaw) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return core::Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  }
  core::Pose2 t_;
  core::Pose2 inv_;
};

}  // namespace pecman::fleet
