#include "onboard/core/control_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pecman::onboard {

core::Result<void> ControlParams::validate() const {
  if (!std::isfinite(rate_hz) || rate_hz < 1.0 || rate_hz > 1000.0) {
    return core::makeError("control.rate_hz = " + std::to_string(rate_hz) +
                           ": expected 1..1000 [Hz]");
  }
  for (auto r : {follower.validate(), clearance.validate(), supervisor.validate(), limiter.validate(), drive.validate(),
                 stop_zone.validate(), motor.validate()}) {
    if (!r) return r;
  }
  if (!std::isfinite(lidar_mount.x) || !std::isfinite(lidar_mount.y) ||
      !std::isfinite(lidar_mount.yaw)) {
    return core::makeError("control.lidar_mount: expected a finite pose");
  }
  return {};
}

ControlCore::ControlCore(const ControlParams& p)
    : p_(p), guard_(p.clearance), follower_(p.follower), supervisor_(p.supervisor), limiter_(p.limiter),
      link_(p.motor) {
  in_.plan_required = true;
  follower_.setGuard(&guard_);
}

core::Result<void> ControlCore::onPlan(double t, std::span<const core::Vec2> path) {
  auto r = follower_.setPath(path);
  if (r) in_.plan_t = t;  // a rejected plan does not count as fresh
  return r;
}

void ControlCore::onPose(double t, const core::Pose2& pose) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) return;
  pose_ = pose;
  in_.pose_t = t;
}

void ControlCore::onCentralHeartbeat(double t) { in_.central_t = t; }

double ControlCore::zoneSpeed() const { return std::max(limiter_.current().v, zone_hold_v_); }

void ControlCore::onCoord(double, const core::CoordCommand& cmd) { coord_ = cmd; }

void ControlCore::onScan(double t, const core::LaserScan& scan) {
  guard_.setScan(t, scan, pose_.compose(p_.lidar_mount));
  scan_in_zone_ = scanPointsInStopZone(scan, p_.lidar_mount, zoneSpeed(), p_.stop_zone) >=
                  p_.stop_zone.min_points;
}

void ControlCore::onObstacles(double, std::span<const core::TrackedObstacle> obstacles) {
  const ZoneOccupancy z = obstacleZoneOccupancy(obstacles, pose_, zoneSpeed(), p_.stop_zone);
  obstacle_in_zone_ = z.occupied;
  obstacle_behind_ = z.behind;
}

void ControlCore::onCanFrame(double t, const can::CanFrame& f) {
  if (p_.motor.profile == can::Profile::kNative) {
    // An EStop frame from another node (a button, a safety PLC) is external.
    const EStopFrameKind k = external_.onCanFrame(t, f);
    if (k != EStopFrameKind::kNotEStop && k != EStopFrameKind::kOwn) return;
  }
  link_.onFrame(t, f);
}

void ControlCore::setBusState(bool down, bool bus_off) {
  in_.bus_down = down;
  in_.bus_off = bus_off;
}

void ControlCore::setExternalEStop(double t, bool active) {
  external_.set(ExternalEStop::kTopic, t, active);
}

SupervisorInputs ControlCore::inputs() const {
  SupervisorInputs in = in_;
  const auto mode = coord_.mode;
  in.plan_required = mode == core::CoordMode::kFollow || mode == core::CoordMode::kKing;
  in.obstacle_in_zone = obstacle_in_zone_;
  in.scan_in_zone = scan_in_zone_;
  in.motor_t = link_.feedback().heartbeat_t;
  in.motor_fault = link_.feedback().fault;
  in.external = external_.active();
  return in;
}

double ControlCore::nextDeadline(double t) const {
  const SupervisorInputs in = inputs();
  const SupervisorParams& sp = p_.supervisor;
  double next = std::numeric_limits<double>::infinity();
  const auto consider = [&](bool enabled, double stamp, double timeout) {
    const double d = stamp + timeout;  // stale once t - stamp > timeout
    if (enabled && std::isfinite(stamp) && d >= t) next = std::min(next, d);
  };
  consider(in.plan_required && (sp.enabled & kReasonPlanStale), in.plan_t, sp.plan_timeout);
  const bool central = (sp.enabled & kReasonCentralLost) != 0;
  consider(central, in.central_t, sp.central_timeout - sp.central_stop_ramp);  // stop begins
  consider(central, in.central_t, sp.central_timeout);                         // zero
  consider(central, in.central_t, sp.central_grace);                           // latch
  consider((sp.enabled & kReasonPoseStale) != 0, in.pose_t, sp.pose_timeout);
  consider((sp.enabled & kReasonMotorLost) != 0, in.motor_t, sp.motor_timeout);  // halt
  consider((sp.enabled & kReasonMotorLost) != 0, in.motor_t, sp.motor_grace);    // latch
  return next;
}

bool ControlCore::wantsEventStep(double t) const {
  const EStopState& last = out_.estop;
  if (last.active) return false;
  const SupervisorInputs in = inputs();
  if (supervisor_.evaluate(t, in) != 0) return true;
  if ((supervisor_.evaluateStops(t, in) & ~last.stopping) != 0) return true;
  const bool moving = out_.cmd.v != 0.0 || out_.cmd.w != 0.0;
  return moving && supervisor_.linkScale(t, in) == 0.0;
}

std::uint32_t ControlCore::requestReset(double t) {
  // The reset frames clear controller faults; judge the reset without the
  // fault (it returns with the next heartbeat if it persists).
  SupervisorInputs in = inputs();
  in.motor_fault = false;
  const std::uint32_t blocking = supervisor_.reset(t, in);
  if (blocking == 0 && pending_ == 0) {
    pending_ = link_.resetFrames(std::span<can::CanFrame>(frames_).first(MotorLink::kMaxFrames));
  }
  return blocking;
}

// The wheel command of this tick from the follower's output and the
// supervisor state (prev: last tick's command).
core::Twist2 ControlCore::command(const core::Twist2& prev, double dt) {
  const EStopState& st = out_.estop;
  if (st.active) {
    ramping_ = false;
    limiter_.stopNow();
    return core::Twist2{};
  }
  if ((st.stopping & kZoneReasons) == 0) {
    zone_hold_v_ = 0.0;
  } else if (zone_hold_v_ == 0.0) {  // a zone stop begins: keep the zone this deep
    zone_hold_v_ = std::max(prev.v, kZoneHoldMin);
  }
  if ((st.stopping & kHaltReasons) != 0) {  // no fresh plan or pose, or the controller is silent
    ramping_ = false;
    limiter_.stopNow();
    return core::Twist2{};
  }
  core::Twist2 c;
  if ((st.stopping & kReasonCentralLost) != 0) {
    if (!ramping_) {  // the controlled stop begins: ramp from what the wheels do now
      ramping_ = true;
      ramp_from_ = prev;
    }
    c = core::Twist2{ramp_from_.v * st.link_scale, ramp_from_.w * st.link_scale};
    limiter_.setCurrent(c);
  } else {
    ramping_ = false;
    c = limiter_.step(out_.follow.cmd, dt);
  }
  if ((st.stopping & kZoneReasons) != 0 && !zoneStopAllows(c, obstacle_behind_)) {
    limiter_.stopNow();  // the zone is occupied and this would approach it
    ramp_from_ = core::Twist2{};
    // Turning in place always passes: keep the follower's turn (at least a
    // quarter of its rotate speed), so a robot whose path bends away from
    // what fills the zone (a wall at a corner, a robot beside the path)
    // turns towards its carrot and the zone can clear. Without it a robot
    // facing a wall corner waited for ever.
    const double w = out_.follow.cmd.w;
    const double floor = 0.25 * p_.follower.rotate_speed;
    if (w == 0.0 || out_.follow.status != FollowStatus::kFollowing) return core::Twist2{};
    const core::Twist2 turn{0.0, std::copysign(std::clamp(std::abs(w), floor, p_.follower.rotate_speed), w)};
    limiter_.setCurrent(turn);
    return turn;
  }
  return c;
}

const TickOutput& ControlCore::step(double t) {
  const double nominal = 1.0 / p_.rate_hz;
  double dt = std::isfinite(last_step_t_) ? t - last_step_t_ : nominal;
  if (!(dt > 0.0) || dt > 10.0 * nominal) dt = nominal;
  last_step_t_ = t;

  out_.estop = supervisor_.step(t, inputs());
  external_.consume();  // the supervisor has seen every assert so far
  // Points farther than the longest chord the follower may check cannot matter.
  guard_.prepare(t, pose_.position(),
                 std::max(p_.follower.max_lookahead, p_.follower.desired_speed * p_.clearance.horizon) +
                     p_.clearance.body_radius + p_.clearance.margin);
  out_.follow = follower_.step(pose_, limiter_.current().v, coord_);
  out_.cmd = command(out_.cmd, dt);
  out_.wheels = toWheels(out_.cmd, p_.drive);
  // frames_[0, pending_) may hold reset frames queued by requestReset().
  std::size_t n = pending_;
  pending_ = 0;
  // Once a controlled link-loss stop has ramped to zero the controllers get
  // an EStop too, so the wheels stop as hard as on a latched e-stop; the host
  // does not latch, and the release goes out when heartbeats return.
  // A silent motor controller gets one at once (it may have missed the zero).
  const std::uint32_t stopping = out_.estop.stopping;
  const bool link_zero = (stopping & kReasonCentralLost) != 0 && out_.estop.link_scale <= 0.0;
  // So does a stale pose (the robot does not know where it is).
  const std::uint32_t hard = stopping & (kReasonMotorLost | kReasonPoseStale);
  const bool motor_estop = out_.estop.active || link_zero || hard != 0;
  const std::uint32_t motor_reasons = out_.estop.active ? out_.estop.reasons : (link_zero ? kReasonCentralLost : 0u) | hard;
  n += link_.commandFrames(t, out_.wheels, motor_estop, motor_reasons,
                           std::span<can::CanFrame>(frames_).subspan(n));
  out_.frames = std::span<const can::CanFrame>(frames_.data(), n);
  return out_;
}

}  // namespace pecman::onboard
