#include "onboard/core/velocity_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pecman::onboard {
namespace {

core::Result<void> need(bool ok, const char* params, const char* field, const char* expected,
                        double value) {
  if (ok) return {};
  return core::makeError(std::string(params) + "." + field + " = " + std::to_string(value) +
                         ": expected " + expected);
}

double finiteOr0(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

core::Result<void> LimiterParams::validate() const {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto fin = [](double x) { return std::isfinite(x); };
  for (auto r : {need(pos(max_v), "limiter", "max_v", "a finite value > 0", max_v),
                 need(fin(min_v) && min_v <= 0.0, "limiter", "min_v", "a finite value <= 0", min_v),
                 need(pos(max_w), "limiter", "max_w", "a finite value > 0", max_w),
                 need(pos(max_accel), "limiter", "max_accel", "a finite value > 0", max_accel),
                 need(pos(max_decel), "limiter", "max_decel", "a finite value > 0", max_decel),
                 need(fin(max_jerk), "limiter", "max_jerk", "a finite value (<= 0: off)", max_jerk),
                 need(pos(max_ang_accel), "limiter", "max_ang_accel", "a finite value > 0",
                      max_ang_accel),
                 need(fin(max_ang_jerk), "limiter", "max_ang_jerk", "a finite value (<= 0: off)",
                      max_ang_jerk)}) {
    if (!r) return r;
  }
  return {};
}

core::Result<void> DiffDriveParams::validate() const {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  for (auto r : {need(pos(wheel_radius), "drive", "wheel_radius", "a finite value > 0 [m]",
                      wheel_radius),
                 need(pos(track_width), "drive", "track_width", "a finite value > 0 [m]",
                      track_width),
                 need(pos(max_wheel_speed), "drive", "max_wheel_speed",
                      "a finite value > 0 [rad/s]", max_wheel_speed)}) {
    if (!r) return r;
  }
  return {};
}

void limitAxis(double target, double dt, const AxisLimits& lim, double& x, double& a) {
  target = std::clamp(finiteOr0(target), lim.lo, lim.hi);
  const double e = target - x;
  if (e == 0.0) {
    a = 0.0;
    return;
  }
  // Speeding up when moving away from zero in the direction of travel.
  const bool growing = (x >= 0.0 && e > 0.0) || (x <= 0.0 && e < 0.0);
  double a_max = growing ? lim.accel : lim.decel;
  if (lim.jerk > 0.0) a_max = std::min(a_max, std::sqrt(2.0 * lim.jerk * std::abs(e)));
  double a_des = std::copysign(std::min(a_max, std::abs(e) / dt), e);
  if (lim.jerk > 0.0) {
    const double da = lim.jerk * dt;
    // Never let jerk limiting keep accelerating away from the target.
    if (a * e < 0.0) a = 0.0;
    a_des = std::clamp(a_des, a - da, a + da);
  }
  a = a_des;
  const double next = x + a * dt;
  if ((e > 0.0 && next >= target) || (e < 0.0 && next <= target)) {
    x = target;
    a = 0.0;
  } else {
    x = next;
  }
}

VelocityLimiter::VelocityLimiter(const LimiterParams& p) : p_(p) {}

core::Twist2 VelocityLimiter::step(const core::Twist2& target, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return cmd_;
  limitAxis(target.v, dt, AxisLimits{p_.min_v, p_.max_v, p_.max_accel, p_.max_decel, p_.max_jerk},
            cmd_.v, accel_v_);
  limitAxis(target.w, dt,
            AxisLimits{-p_.max_w, p_.max_w, p_.max_ang_accel, p_.max_ang_accel, p_.max_ang_jerk},
            cmd_.w, accel_w_);
  return cmd_;
}

void VelocityLimiter::stopNow() {
  cmd_ = core::Twist2{};
  accel_v_ = accel_w_ = 0.0;
}

void VelocityLimiter::setCurrent(const core::Twist2& c) {
  cmd_ = core::Twist2{finiteOr0(c.v), finiteOr0(c.w)};
  accel_v_ = accel_w_ = 0.0;
}

WheelSpeeds toWheels(const core::Twist2& t, const DiffDriveParams& p) {
  if (!std::isfinite(t.v) || !std::isfinite(t.w)) return WheelSpeeds{};
  const double half = 0.5 * p.track_width;
  WheelSpeeds w{(t.v - t.w * half) / p.wheel_radius, (t.v + t.w * half) / p.wheel_radius};
  const double peak = std::max(std::abs(w.left), std::abs(w.right));
  if (peak > p.max_wheel_speed) {
    const double s = p.max_wheel_speed / peak;
    w.left *= s;
    w.right *= s;
  }
  return w;
}

core::Twist2 fromWheels(const WheelSpeeds& w, const DiffDriveParams& p) {
  return core::Twist2{0.5 * p.wheel_radius * (w.left + w.right),
                      p.wheel_radius * (w.right - w.left) / p.track_width};
}

}  // namespace pecman::onboard
