// Velocity limits, acceleration and jerk smoothing for a (v, w) command, and
// differential-drive kinematics.
//
// VelocityLimiter::step is O(1), allocation-free and deterministic: time is
// passed in as dt. Single-threaded (owned by the control loop).
#pragma once

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"

namespace pecman::onboard {

struct LimiterParams {
  double max_v = 0.6;          ///< [m/s] forward limit
  double min_v = -0.2;         ///< [m/s] reverse limit (<= 0)
  double max_w = 1.5;          ///< [rad/s] |w| limit
  double max_accel = 0.8;      ///< [m/s^2] speeding up (|v| growing)
  double max_decel = 1.5;      ///< [m/s^2] slowing down (|v| shrinking)
  double max_jerk = 4.0;       ///< [m/s^3]; <= 0 disables jerk limiting
  double max_ang_accel = 3.0;  ///< [rad/s^2]
  double max_ang_jerk = 15.0;  ///< [rad/s^3]; <= 0 disables
  /// Errors name the field and what was expected.
  core::Result<void> validate() const;
};

/// Limits one axis (v or w): saturation, then an acceleration bound that
/// depends on whether |x| grows or shrinks, then a jerk bound on the change
/// of acceleration. The acceleration is also capped by sqrt(2 * jerk * |e|)
/// so the axis arrives at its target without overshoot.
struct AxisLimits {
  double lo, hi, accel, decel, jerk;
};

class VelocityLimiter {
 public:
  explicit VelocityLimiter(const LimiterParams& p);

  /// Advances the smoothed command by dt [s] towards `target` and returns
  /// it. Non-finite target components are treated as 0; dt <= 0 or NaN
  /// returns the current command unchanged.
  core::Twist2 step(const core::Twist2& target, double dt);
  /// Immediate stop: the next output is (0, 0) with zero acceleration
  /// (the e-stop path bypasses smoothing).
  void stopNow();
  /// Sets the smoothed command to `c` with zero acceleration (a caller that
  /// overrides the output, e.g. a controlled stop, keeps the limiter in step:
  /// it ramps up from `c` afterwards). Non-finite components become 0.
  void setCurrent(const core::Twist2& c);
  const core::Twist2& current() const { return cmd_; }
  const LimiterParams& params() const { return p_; }

 private:
  LimiterParams p_;
  core::Twist2 cmd_;
  double accel_v_ = 0.0;
  double accel_w_ = 0.0;
};

/// One axis step, exposed for tests: advances (x, a) towards target.
void limitAxis(double target, double dt, const AxisLimits& lim, double& x, double& a);

struct DiffDriveParams {
  double wheel_radius = 0.05;     ///< [m]
  double track_width = 0.30;      ///< [m] distance between the wheel contact points
  double max_wheel_speed = 30.0;  ///< [rad/s] per wheel
  core::Result<void> validate() const;
};

/// Wheel angular velocities [rad/s], positive = drives the robot forward.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

/// (v, w) -> wheel speeds. If a wheel would exceed max_wheel_speed both are
/// scaled by the same factor, which keeps the curvature. Non-finite input
/// gives zero speeds.
WheelSpeeds toWheels(const core::Twist2& t, const DiffDriveParams& p);
/// Wheel speeds -> body twist (odometry).
core::Twist2 fromWheels(const WheelSpeeds& w, const DiffDriveParams& p);

}  // namespace pecman::onboard
