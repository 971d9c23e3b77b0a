// Plain robot-state types shared by onboard and central code.
#pragma once

#include <cmath>

#include "shared/core/geometry.hpp"

namespace pecman::core {

/// Planar pose: position [m] and heading yaw [rad], counter-clockwise from +x.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  Vec2 position() const { return Vec2(x, y); }
  /// Maps a point from this pose's frame into the parent frame.
  Vec2 apply(const Vec2& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Vec2(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
  }
  /// this ∘ other (other expressed in this pose's frame).
  Pose2 compose(const Pose2& o) const {
    const Vec2 p = apply(o.position());
    return Pose2{p.x(), p.y(), normalizeAngle(yaw + o.yaw)};
  }
  Pose2 inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Pose2{-(c * x + s * y), s * x - c * y, normalizeAngle(-yaw)};
  }
  static double normalizeAngle(double a) {
    a = std::fmod(a + M_PI, 2.0 * M_PI);
    if (a < 0.0) a += 2.0 * M_PI;
    return a - M_PI;
  }
};

/// Body velocity of a planar robot: linear v [m/s] along +x of the body,
/// angular w [rad/s] counter-clockwise.
struct Twist2 {
  double v = 0.0;
  double w = 0.0;
};

}  // namespace pecman::core
