#include "onboard/app/probe/probe.hpp"

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>

#include "onboard/app/probe/probe_core.hpp"
#include "onboard/app/probe/probe_scenarios.hpp"

namespace pecman::onboard::probe {

std::string fmt(const char* f, ...) {
  char buf[256];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

bool start(Probe& p) {
  // A pecman-onboard left latched by an earlier probe run (its heartbeats
  // stopped when that probe exited) gets a reset request, every 2 s.
  double last_reset = -1e9;
  const auto ready = [&] {
    if (p.estop.valid && p.estop.active && p.estop.text.rfind("e-stop at", 0) == 0 &&
        p.now() - last_reset > 2.0) {
      p.publishEstop(false);
      last_reset = p.now();
    }
    return p.moving(0.5);
  };
  if (!p.runUntil(ready, p.opt.start_timeout)) {
    p.fail(fmt("the robot did not start driving within %.0f s (estop_state: ", p.opt.start_timeout) +
           (p.estop.valid ? p.estop.text : std::string("never received")) + ")");
    return false;
  }
  p.note(fmt("driving; %llu host frames so far", static_cast<unsigned long long>(p.world.hostFrames())));
  return true;
}

namespace {

void driveStraight(Probe& p) {
  if (!start(p)) return;
  const std::size_t m = p.mark();
  const core::Pose2 p0 = p.world.pose();
  const std::uint64_t hb0 = p.robot_heartbeats;
  p.runFor(2.0);
  std::size_t n = 0, bad = 0;
  double sum = 0.0;
  for (std::size_t i = m; i < p.commands.size(); ++i) {
    const HostCommand& c = p.commands[i];
    if (!c.velocity) continue;
    ++n;
    sum += 0.5 * (c.left + c.right);
    if (!c.forward(0.3) || std::abs(c.left - c.right) > 0.1 * std::max(c.left, c.right)) ++bad;
  }
  const double dist = core::dist(p.world.pose().position(), p0.position());
  p.metric("straight_mean_wheel_rad_s", n ? sum / static_cast<double>(n) : 0.0);
  p.metric("straight_distance_m", dist);
  p.note(fmt("straight: %.0f velocity frames, mean wheel speed %.2f rad/s, %.2f m in 2 s",
             static_cast<double>(n), n ? sum / static_cast<double>(n) : 0.0, dist));
  if (n < 20) p.fail(fmt("straight: only %.0f velocity frames in 2 s", static_cast<double>(n)));
  if (bad > n / 10) p.fail(fmt("straight: %.0f of %.0f frames not forward and equal", static_cast<double>(bad), static_cast<double>(n)));
  if (dist < 0.5) p.fail(fmt("straight: the robot moved only %.2f m in 2 s", dist));
  if (p.estop.active) p.fail("straight: e-stop active while driving: " + p.estop.text);
  if (p.robot_heartbeats - hb0 < 5) p.fail("straight: fewer than 5 /<robot>/heartbeat samples in 2 s");
}

void driveCurve(Probe& p) {
  if (!start(p)) return;
  const double radius = 2.0;
  p.setArcPlan(radius, M_PI / 2.0);
  const double yaw0 = p.world.pose().yaw;
  p.runFor(1.0);  // settle onto the arc
  const std::size_t m = p.mark();
  p.runFor(2.0);
  std::size_t n = 0, right_faster = 0;
  double ratio = 0.0;
  for (std::size_t i = m; i < p.commands.size(); ++i) {
    const HostCommand& c = p.commands[i];
    if (!c.velocity || c.left + c.right <= 0.1) continue;
    ++n;
    if (c.right > c.left) ++right_faster;
    ratio += (c.right - c.left) / (c.right + c.left);
  }
  ratio = n ? ratio / static_cast<double>(n) : 0.0;
  const double turned = core::Pose2::normalizeAngle(p.world.pose().yaw - yaw0);
  const double expect = 0.5 * p.cfg.control.drive.track_width / radius;  // (r-l)/(r+l) = k * track / 2
  p.metric("curve_wheel_ratio", ratio);
  p.metric("curve_expected_ratio", expect);
  p.metric("curve_turned_rad", turned);
  p.note(fmt("curve: (right-left)/(right+left) = %.3f (pure kinematics %.3f), turned %.2f rad", ratio, expect, turned));
  if (n < 20) p.fail(fmt("curve: only %.0f velocity frames", static_cast<double>(n)));
  if (right_faster < n * 8 / 10) p.fail(fmt("curve: right wheel faster in only %.0f of %.0f frames", static_cast<double>(right_faster), static_cast<double>(n)));
  if (ratio < 0.5 * expect || ratio > 2.0 * expect) p.fail(fmt("curve: wheel ratio %.3f far from %.3f", ratio, expect));
  if (turned < 0.5) p.fail(fmt("curve: turned only %.2f rad in 3 s", turned));
}

// King/flee/push layer: HOLD stops without an e-stop (no plan needed),
// FLEE drives to a target off the path, FOLLOW resumes the plan.
void coord(Probe& p) {
  if (!start(p)) return;
  p.publishCoord(core::CoordMode::kHold);
  p.send_plan = false;  // not needed while holding: must not trip PLAN_STALE
  std::size_t m = p.mark();
  p.runFor(p.cfg.control.supervisor.plan_timeout + 0.8);
  std::size_t nonzero_late = 0;
  const double settle = p.commands.empty() ? 0.0 : p.now() - 0.5;  // decelerated by then
  for (std::size_t i = m; i < p.commands.size(); ++i) {
    if (p.commands[i].t > settle && p.commands[i].velocity && p.commands[i].own > 0.01) ++nonzero_late;
  }
  if (nonzero_late > 0) p.fail(fmt("coord HOLD: %zu non-zero velocity frames after settling", nonzero_late));
  if (p.estop.active) p.fail("coord HOLD: e-stop active (HOLD must not need a plan): " + p.estop.text);
  // FLEE to a point ahead-left (28 deg, no turn in place): a left turn, closer.
  const core::Pose2 r0 = p.world.pose();
  const core::Vec2 target = r0.apply(core::Vec2(1.5, 0.8));
  p.publishCoord(core::CoordMode::kFlee, target, 0.5);
  m = p.mark();
  p.runFor(2.5);
  std::size_t left_turn = 0, moving = 0;
  for (std::size_t i = m; i < p.commands.size(); ++i) {
    const HostCommand& c = p.commands[i];
    if (!c.velocity || c.left + c.right <= 0.05) continue;
    ++moving;
    if (c.right > c.left) ++left_turn;
  }
  const double d0 = core::dist(r0.position(), target), d1 = core::dist(p.world.pose().position(), target);
  p.metric("coord_flee_distance_gain_m", d0 - d1);
  p.note(fmt("coord FLEE: %zu moving frames, %zu turning left, distance to target %.2f -> %.2f m", moving, left_turn, d0, d1));
  if (moving < 10 || left_turn < moving / 2) p.fail("coord FLEE: the robot did not drive towards the target on its left");
  if (!(d1 < d0 - 0.3)) p.fail(fmt("coord FLEE: distance to the target %.2f -> %.2f m", d0, d1));
  if (p.estop.active) p.fail("coord FLEE: e-stop active: " + p.estop.text);
  // FOLLOW again with a fresh plan from here.
  // (the plan first: switching to FOLLOW with a stale plan would trip PLAN_STALE)
  p.setStraightPlan(100.0);
  p.send_plan = true;
  p.runFor(0.3);
  p.publishCoord(core::CoordMode::kFollow);
  if (!p.runUntil([&] { return p.moving(0.5); }, 5.0)) p.fail("coord FOLLOW: did not drive the plan again");
}

void odriveStartup(Probe& p) {
  if (p.cfg.control.motor.profile != can::Profile::kODrive) {
    p.fail("odrive-startup needs can.profile: odrive");
    return;
  }
  if (!start(p)) return;
  const char* axis[2] = {"left", "right"};
  for (int a = 0; a < 2; ++a) {
    const AxisStartup& s = p.world.startup()[a];
    const std::string n = axis[a];
    if (s.mode_t < 0.0) p.fail(n + " axis: no Set_Controller_Mode(VELOCITY, configured input mode)");
    if (s.wrong_mode) p.fail(n + " axis: a Set_Controller_Mode with other values was sent");
    if (s.closed_loop_t < 0.0) p.fail(n + " axis: no Set_Axis_State(CLOSED_LOOP_CONTROL)");
    if (s.mode_t >= 0.0 && s.closed_loop_t >= 0.0 && s.closed_loop_t < s.mode_t) {
      p.fail(n + " axis: CLOSED_LOOP_CONTROL requested before the controller mode");
    }
    // MotorLink sends the tick's Set_Input_Vel before the (re-)arm frames of
    // that tick: allow them in the same tick, not an earlier one.
    const double tick = 1.0 / p.cfg.control.rate_hz;
    if (s.first_vel_t >= 0.0 && s.first_vel_t < s.closed_loop_t - 0.5 * tick) {
      p.fail(n + " axis: non-zero velocity in a tick before CLOSED_LOOP_CONTROL was requested");
    }
    if (s.running_t < 0.0) p.fail(n + " axis: heartbeat never reported CLOSED_LOOP_CONTROL");
    if (s.running_t >= 0.0 && s.closed_loop_t >= 0.0) p.metric(n + "_closed_loop_s", s.running_t - s.closed_loop_t);
  }
  p.note("odrive start-up: mode -> closed loop -> velocity per axis checked");
  driveStraight(p);
}

void runScenario(Probe& p, const std::string& name) {
  if (name == "drive-straight") return driveStraight(p);
  if (name == "drive-curve") return driveCurve(p);
  if (name == "odrive-startup") return odriveStartup(p);
  if (name == "latency") return latency(p);
  if (name == "coord") return coord(p);
  if (!start(p)) return;
  if (runStopScenario(p, name)) return;
  if (name == "obstacles") {
    p.publishMap();
    p.send_scan = true;
    const core::Vec2 truth = p.world.pose().apply(core::Vec2(2.5, 1.5));
    p.discs = {core::Circle{truth, 0.25}};
    p.runFor(3.0);
    std::size_t near = 0, far = 0;
    double err = 1e9;
    for (const auto& o : p.obstacles) {
      const double d = core::dist(o.pos, truth);
      (d < 0.4 ? near : far)++;
      err = std::min(err, d);
    }
    p.note(fmt("obstacles: %.0f near the disc (best error %.3f m), %.0f elsewhere", static_cast<double>(near), err, static_cast<double>(far)));
    if (p.obstacles_t < 0.0) return p.fail("obstacles: no /<robot>/obstacles message received");
    if (near != 1) p.fail(fmt("obstacles: %.0f tracks near the unmapped disc, want 1", static_cast<double>(near)));
    if (far != 0) p.fail(fmt("obstacles: %.0f tracks away from it (mapped walls must be explained)", static_cast<double>(far)));
    if (p.estop.active) p.fail("obstacles: e-stop became active: " + p.estop.text);
    p.metric("obstacle_error_m", err);
    return;
  }
  p.fail("unknown scenario '" + name + "'");
}

}  // namespace

const std::vector<std::string>& scenarioNames() {
  static const std::vector<std::string> names = {
      "drive-straight", "drive-curve", "odrive-startup", "central-lost", "central-gap", "plan-stale", "pose-stale", "pose-gap",
      "motor-lost", "motor-gap", "motor-fault", "bus-down", "external", "scan-zone", "obstacles", "latency", "coord"};
  return names;
}

ProbeReport runProbe(const ProbeOptions& o) {
  ProbeReport r;
  Probe p(o, r);
  if (auto i = p.init(); !i) {
    r.ok = false;
    r.failures.push_back("probe set-up: " + i.error().message);
    return r;
  }
  std::printf("probe: listening on %s, scenario %s\n", o.cfg.can_bus.c_str(), o.scenario.c_str());
  std::fflush(stdout);
  runScenario(p, o.scenario);
  p.metric("host_frames", static_cast<double>(p.world.hostFrames()));
  return r;
}

}  // namespace pecman::onboard::probe
