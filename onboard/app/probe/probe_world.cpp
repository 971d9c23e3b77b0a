#include "onboard/app/probe/probe_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "onboard/core/velocity_limiter.hpp"

namespace pecman::onboard::probe {

namespace native = can::native;
namespace odrive = can::odrive;

ProbeWorld::ProbeWorld(const app::OnboardConfig& c) : c_(c) {}

std::optional<HostCommand> ProbeWorld::onFrame(double t, const can::CanFrame& f) {
  const can::Decoded d = can::decodeAny(f, c_.control.motor.profile);
  std::optional<HostCommand> out;
  if (c_.control.motor.profile == can::Profile::kODrive) {
    onODrive(t, d, out);
  } else {
    onNative(t, d, out);
  }
  if (out) ++host_frames_;
  return out;
}

void ProbeWorld::onNative(double t, const can::Decoded& d, std::optional<HostCommand>& out) {
  const std::uint8_t node = c_.control.motor.native_node;
  if (const auto* e = std::get_if<native::EStop>(&d); e && e->source_node == native::kHostNode) {
    if (e->active) out = HostCommand{t, true, false, 0.0, 0.0, 0.0};
  } else if (const auto* w = std::get_if<native::WheelCommand>(&d); w && w->node == node) {
    const double l = w->mode == 0 ? 0.0 : w->left, r = w->mode == 0 ? 0.0 : w->right;
    out = HostCommand{t, false, true, l, r, std::max(std::abs(l), std::abs(r))};
  } else if (const auto* s = std::get_if<native::WheelState>(&d); s && s->node == node) {
    advance(t);
    meas_l_ = s->left_vel;
    meas_r_ = s->right_vel;
  } else if (const auto* h = std::get_if<native::Heartbeat>(&d); h && h->node == node) {
    ctrl_hb_t_ = t;
  }
}

void ProbeWorld::onODrive(double t, const can::Decoded& d, std::optional<HostCommand>& out) {
  const MotorLinkParams& m = c_.control.motor;
  const auto axisOf = [&](std::uint8_t n) {
    return n == m.odrive_left_node ? 0 : n == m.odrive_right_node ? 1 : -1;
  };
  const auto wheel = [&](int a, double rev_s) {
    return rev_s * 2.0 * M_PI / m.gear_ratio * (a == 0 ? m.left_sign : m.right_sign);
  };
  if (const auto* v = std::get_if<odrive::SetInputVel>(&d)) {
    const int a = axisOf(v->node);
    if (a < 0) return;
    (a == 0 ? cmd_l_ : cmd_r_) = wheel(a, static_cast<double>(v->vel));
    if (v->vel != 0.0f && startup_[a].first_vel_t < 0.0) startup_[a].first_vel_t = t;
    out = HostCommand{t, false, true, cmd_l_, cmd_r_, std::abs(a == 0 ? cmd_l_ : cmd_r_)};
  } else if (const auto* e = std::get_if<odrive::Estop>(&d)) {
    if (axisOf(e->node) >= 0) out = HostCommand{t, true, false, 0.0, 0.0, 0.0};
  } else if (const auto* cm = std::get_if<odrive::SetControllerMode>(&d)) {
    const int a = axisOf(cm->node);
    if (a < 0) return;
    const bool right = cm->control == odrive::ControlMode::kVelocity && cm->input == m.odrive_input_mode;
    if (!right) startup_[a].wrong_mode = true;
    if (right && startup_[a].mode_t < 0.0) startup_[a].mode_t = t;
  } else if (const auto* as = std::get_if<odrive::SetAxisState>(&d)) {
    const int a = axisOf(as->node);
    if (a >= 0 && as->state == odrive::AxisState::kClosedLoopControl && startup_[a].closed_loop_t < 0.0) {
      startup_[a].closed_loop_t = t;
    }
  } else if (const auto* h = std::get_if<odrive::Heartbeat>(&d)) {
    const int a = axisOf(h->node);
    if (a < 0) return;
    axis_hb_t_[a] = t;
    ctrl_hb_t_ = std::min(axis_hb_t_[0], axis_hb_t_[1]);
    if (h->axis_state == odrive::AxisState::kClosedLoopControl && startup_[a].running_t < 0.0) {
      startup_[a].running_t = t;
    }
  } else if (const auto* ee = std::get_if<odrive::EncoderEstimates>(&d)) {
    const int a = axisOf(ee->node);
    if (a < 0 || !std::isfinite(ee->vel)) return;
    advance(t);
    (a == 0 ? meas_l_ : meas_r_) = wheel(a, static_cast<double>(ee->vel));
  }
}

void ProbeWorld::advance(double t) {
  if (last_t_ >= 0.0 && t > last_t_) {
    const core::Twist2 b = fromWheels(WheelSpeeds{meas_l_, meas_r_}, c_.control.drive);
    const double dt = t - last_t_;
    pose_.x += b.v * std::cos(pose_.yaw) * dt;
    pose_.y += b.v * std::sin(pose_.yaw) * dt;
    pose_.yaw = core::Pose2::normalizeAngle(pose_.yaw + b.w * dt);
  }
  if (t > last_t_) last_t_ = t;
}

core::LaserScan ProbeWorld::scan(const core::WallMap& walls, const std::vector<core::Circle>& discs,
                                 double range_max) const {
  core::LaserScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / 360.0;
  s.range_min = 0.05;
  s.range_max = range_max;
  s.ranges.assign(360, std::numeric_limits<float>::infinity());
  const core::Vec2 o = pose_.position();
  for (int i = 0; i < 360; ++i) {
    const double a = pose_.yaw + s.angle_min + i * s.angle_increment;
    const core::Vec2 dir(std::cos(a), std::sin(a));
    double best = range_max;
    if (const auto hit = walls.rayCast(o, dir, range_max)) best = hit->range;
    for (const core::Circle& c : discs) {  // |o + t dir - c| = r, smallest t > 0
      const core::Vec2 oc = o - c.c;
      const double b = oc.dot(dir), cc = oc.squaredNorm() - c.r * c.r, disc = b * b - cc;
      if (disc < 0.0) continue;
      const double tt = -b - std::sqrt(disc);
      if (tt > 0.0 && tt < best) best = tt;
    }
    if (best < range_max) s.ranges[i] = static_cast<float>(best);
  }
  return s;
}

core::OccupancyGrid Room::grid() const {
  core::OccupancyGrid g;
  g.resolution = resolution;
  g.width = static_cast<std::uint32_t>(std::lround((x1 - x0) / resolution)) + 1;
  g.height = static_cast<std::uint32_t>(std::lround((y1 - y0) / resolution)) + 1;
  g.origin = core::Pose2{x0 - 0.5 * resolution, y0 - 0.5 * resolution, 0.0};
  g.data.assign(std::size_t{g.width} * g.height, 0);
  for (std::uint32_t y = 0; y < g.height; ++y) {
    for (std::uint32_t x = 0; x < g.width; ++x) {
      if (x == 0 || y == 0 || x + 1 == g.width || y + 1 == g.height) {
        g.data[std::size_t{y} * g.width + x] = 100;
      }
    }
  }
  return g;
}

core::WallMap Room::walls() const {
  core::WallMap m(core::Box{core::Vec2(x0 - 1, y0 - 1), core::Vec2(x1 + 1, y1 + 1)}, 0.5);
  const core::Vec2 a(x0, y0), b(x1, y0), c(x1, y1), d(x0, y1);
  for (const core::Segment& s : {core::Segment{a, b}, core::Segment{b, c}, core::Segment{c, d},
                                 core::Segment{d, a}}) {
    (void)m.addWall(s);
  }
  return m;
}

}  // namespace pecman::onboard::probe
