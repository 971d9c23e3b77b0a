// Differential-drive kinematics and the motor-controller feedback decoder:
// what turns pecman-motor-sim's (or a real controller's) encoder frames into
// body motion in the world simulator. Pure: no sockets, no clock.
//
// Conventions (docs/CAN.md): wheel angles in rad, positive = the wheel drives
// the robot forward. native profile: Encoder 0x180+node carries both wheel
// angles as wrapping int32 counts of 1e-4 rad; odrive: Get_Encoder_Estimates
// per axis node in motor revolutions, wheel rad = rev * 2 pi / gear_ratio *
// sign. The first frame of a wheel only sets its reference (no motion).
#pragma once

#include <cstdint>

#include "shared/can/can_frame.hpp"
#include "shared/core/pose.hpp"
#include "tools/world/world_config.hpp"

namespace pecman::world {

/// Moves `pose` along a circular arc: `ds` [m] along the path, turning by
/// `dtheta` [rad] (exact for constant wheel speeds over the step).
core::Pose2 integrateArc(const core::Pose2& pose, double ds, double dtheta);

/// Body displacement of a differential drive from wheel rotations [rad].
struct BodyDelta {
  double ds = 0.0;      ///< [m] along the heading
  double dtheta = 0.0;  ///< [rad] counter-clockwise
};
BodyDelta wheelsToBody(double left_rad, double right_rad, double wheel_radius, double track_width);

/// Wheel rotation since the last takeDelta() [rad].
struct WheelDelta {
  double left = 0.0;
  double right = 0.0;
};

/// Decodes one robot's encoder frames (either profile) into accumulated
/// wheel rotation. Single-threaded; O(1) per frame; no allocation.
class WheelOdometry {
 public:
  /// A wheel step larger than this between two frames [rad] is taken as a
  /// controller restart (encoder reset): the wheel is re-referenced and the
  /// step ignored (counted in resets()).
  static constexpr double kMaxStep = 20.0;

  explicit WheelOdometry(const CanParams& p) : p_(p) {}

  /// Feeds one received frame; true if it was an encoder frame of this
  /// robot's controller(s) and was used.
  bool onFrame(const can::CanFrame& f);
  /// Rotation accumulated since the last call, then reset to zero.
  WheelDelta takeDelta();

  std::uint64_t framesUsed() const { return used_; }
  std::uint64_t framesIgnored() const { return ignored_; }
  std::uint64_t resets() const { return resets_; }
  /// True once both wheels have a reference.
  bool referenced() const { return have_[0] && have_[1]; }

 private:
  void addNative(std::int32_t raw_l, std::int32_t raw_r);
  void addOdrive(int wheel, double angle);
  void addStep(int wheel, double step);

  CanParams p_;
  bool have_[2] = {false, false};
  std::int32_t raw_[2] = {0, 0};     // native: last counts
  double angle_[2] = {0.0, 0.0};     // odrive: last angles [rad]
  WheelDelta acc_;
  std::uint64_t used_ = 0, ignored_ = 0, resets_ = 0;
};

}  // namespace pecman::world
