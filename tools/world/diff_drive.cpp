#include "tools/world/diff_drive.hpp"

#include <cmath>

#include "shared/can/native_protocol.hpp"
#include "shared/can/odrive_cansimple.hpp"

namespace pecman::world {

core::Pose2 integrateArc(const core::Pose2& pose, double ds, double dtheta) {
  core::Pose2 out = pose;
  if (std::abs(dtheta) < 1e-9) {
    const double mid = pose.yaw + 0.5 * dtheta;
    out.x += ds * std::cos(mid);
    out.y += ds * std::sin(mid);
  } else {
    const double r = ds / dtheta;
    out.x += r * (std::sin(pose.yaw + dtheta) - std::sin(pose.yaw));
    out.y -= r * (std::cos(pose.yaw + dtheta) - std::cos(pose.yaw));
  }
  out.yaw = core::Pose2::normalizeAngle(pose.yaw + dtheta);
  return out;
}

BodyDelta wheelsToBody(double left_rad, double right_rad, double wheel_radius, double track_width) {
  return BodyDelta{0.5 * wheel_radius * (left_rad + right_rad),
                   wheel_radius * (right_rad - left_rad) / track_width};
}

bool WheelOdometry::onFrame(const can::CanFrame& f) {
  if (p_.profile == can::Profile::kNative) {
    if (const auto e = can::native::decodeEncoder(f); e && e->node == p_.node) {
      addNative(e->left_raw, e->right_raw);
      ++used_;
      return true;
    }
  } else if (const auto e = can::odrive::decodeEncoderEstimates(f)) {
    const int wheel = e->node == p_.left_node ? 0 : e->node == p_.right_node ? 1 : -1;
    if (wheel >= 0 && std::isfinite(e->pos)) {
      const int sign = wheel == 0 ? p_.left_sign : p_.right_sign;
      addOdrive(wheel, static_cast<double>(e->pos) * 2.0 * M_PI / p_.gear_ratio * sign);
      ++used_;
      return true;
    }
  }
  ++ignored_;
  return false;
}

void WheelOdometry::addStep(int wheel, double step) {
  if (std::abs(step) > kMaxStep) {
    ++resets_;
    return;
  }
  (wheel == 0 ? acc_.left : acc_.right) += step;
}

void WheelOdometry::addNative(std::int32_t raw_l, std::int32_t raw_r) {
  const std::int32_t raw[2] = {raw_l, raw_r};
  for (int w = 0; w < 2; ++w) {
    if (have_[w]) addStep(w, can::native::encoderDelta(raw_[w], raw[w]));
    raw_[w] = raw[w];
    have_[w] = true;
  }
}

void WheelOdometry::addOdrive(int wheel, double angle) {
  if (have_[wheel]) addStep(wheel, angle - angle_[wheel]);
  angle_[wheel] = angle;
  have_[wheel] = true;
}

WheelDelta WheelOdometry::takeDelta() {
  const WheelDelta d = acc_;
  acc_ = WheelDelta{};
  return d;
}

}  // namespace pecman::world
