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

namespace pecman::onboard::probe {
namespace {

[[gnu::format(printf, 1, 2)]] std::string fmt(const char* f, ...) {
  char buf[256];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

// Drive until armed and moving forward (every scenario starts with this).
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

struct Trip {
  std::uint32_t reason;    // expected EStopReason bit
  const char* name;
  std::function<void()> trigger;  // takes the source away
  std::function<double()> deadline_ref;  // when the e-stop becomes due (probe clock)
  double timeout;          // configured timeout added to deadline_ref
  std::function<void()> restore;  // brings the source back
  double hold = 0.0;       // keep the source away until deadline_ref + hold (latching point)
};

// Trigger, check zero frames by the deadline, latched after recovery, reset.
void tripLatchReset(Probe& p, const Trip& tr) {
  const std::size_t m = p.mark();
  const double t_trig = p.now();
  tr.trigger();
  const double period = 1.0 / p.cfg.control.rate_hz;
  const auto due = [&] { return tr.deadline_ref() + tr.timeout; };
  const bool got = p.runUntil([&] { return p.firstZeroSince(m) < p.commands.size(); },
                              std::max(0.0, due() - p.now()) + p.opt.slack + 2.0 * period + 1.0);
  if (!got) {
    p.fail(std::string(tr.name) + ": no zero-velocity frame after the trigger");
    return;
  }
  const std::size_t z = p.firstZeroSince(m);
  const double lat = p.commands[z].t - due();
  p.metric(std::string(tr.name) + "_latency_s", lat);
  p.note(std::string(tr.name) + fmt(": zero-velocity frame %.3f ms after the deadline (%.3f s after the trigger)",
                                    lat * 1e3, p.commands[z].t - t_trig));
  if (lat > p.opt.slack) p.fail(std::string(tr.name) + fmt(": zero-velocity frame %.1f ms after its deadline (slack %.0f ms)", lat * 1e3, p.opt.slack * 1e3));
  if (!p.runUntil([&] { return p.estop.valid && p.estop.active && (p.estop.reasons & tr.reason); }, 1.0 + p.opt.slack)) {
    p.fail(std::string(tr.name) + fmt(": estop_state does not report reason bit 0x%03x", tr.reason) +
           " (got '" + p.estop.text + "')");
  }
  if (tr.hold > 0.0) {  // a graded source: latched only once hold has passed
    p.runFor(std::max(0.0, tr.deadline_ref() + tr.hold - p.now()) + p.opt.slack);
  }
  tr.restore();
  p.runFor(1.0);  // the source is healthy again: the e-stop must stay latched
  if (const std::size_t n = p.nonZeroSince(z + 1); n > 0) {
    p.fail(std::string(tr.name) + fmt(": not latched: %.0f non-zero velocity frames after the e-stop", static_cast<double>(n)));
  }
  if (!(p.estop.active && (p.estop.reasons & tr.reason))) {
    p.fail(std::string(tr.name) + ": estop_state no longer active after the source recovered (not latched)");
  }
  const double t_reset = p.now();
  p.publishEstop(false);
  if (!p.runUntil([&] { return p.moving(0.2); }, p.cfg.reset_clear_time + 3.0 + p.opt.slack)) {
    p.fail(std::string(tr.name) + ": did not drive again after the reset (/estop false); estop_state '" + p.estop.text + "'");
    return;
  }
  p.metric(std::string(tr.name) + "_reset_to_drive_s", p.now() - t_reset);
}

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

void latency(Probe& p) {
  if (!start(p)) return;
  // external: from just before the /estop true write; central: from the
  // last heartbeat written + central_timeout (the deadline, sender side).
  const bool central = p.opt.latency_source == "central";
  if (!central && p.opt.latency_source != "external") return p.fail("--latency-source: expected external or central");
  std::vector<double> lat;
  for (int i = 0; i < p.opt.repeat; ++i) {
    const std::size_t m = p.mark();
    double t0 = p.now();
    if (central) {
      p.send_hb = false;
    } else {
      p.publishEstop(true);
    }
    if (!p.runUntil([&] { return p.firstZeroSince(m) < p.commands.size(); }, 1.0 + p.opt.slack)) {
      p.fail(fmt("latency cycle %d: no zero-velocity frame within 1 s", i));
      return;
    }
    if (central) t0 = p.last_hb_sent + p.cfg.control.supervisor.central_timeout;
    lat.push_back(p.commands[p.firstZeroSince(m)].t - t0);
    p.send_hb = true;
    p.runFor(0.1);
    p.publishEstop(false);
    if (!p.runUntil([&] { return p.moving(0.1); }, p.cfg.reset_clear_time + 3.0)) {
      p.fail(fmt("latency cycle %d: no driving after the reset", i));
      return;
    }
  }
  std::sort(lat.begin(), lat.end());
  const auto q = [&](double f) { return lat[std::min(lat.size() - 1, static_cast<std::size_t>(f * static_cast<double>(lat.size())))]; };
  const std::string k = p.opt.latency_source + "_estop_";
  p.metric(k + "p50_s", q(0.5));
  p.metric(k + "p99_s", q(0.99));
  p.metric(k + "max_s", lat.back());
  p.note(p.opt.latency_source + fmt(" e-stop -> zero-velocity frame over %.0f cycles: ", static_cast<double>(lat.size())) +
         fmt("p50 %.3f ms, p99 %.3f ms, max %.3f ms", q(0.5) * 1e3, q(0.99) * 1e3, lat.back() * 1e3));
}

// Graded link loss: a heartbeat gap shorter than central_grace brings the
// wheels to zero by central_timeout, then EStops the controllers (the host
// does not latch), and the robot drives again by itself when heartbeats
// return (no reset).
void centralGap(Probe& p) {
  const SupervisorParams& sp = p.cfg.control.supervisor;
  const std::size_t m = p.mark();
  p.send_hb = false;
  const double gap = std::min(sp.central_timeout + 0.25, 0.5 * (sp.central_timeout + sp.central_grace));
  p.runFor(gap);
  const double due = p.last_hb_sent + sp.central_timeout;
  const std::size_t z = p.firstZeroSince(m);
  if (z >= p.commands.size()) {
    p.send_hb = true;
    return p.fail(fmt("central_gap: no zero-velocity frame during a %.0f ms gap", gap * 1e3));
  }
  const double lat = p.commands[z].t - due;
  p.metric("central_gap_zero_after_deadline_s", lat);
  p.note(fmt("central_gap: zero-velocity frame %.3f ms after last heartbeat + central_timeout", lat * 1e3));
  if (lat > p.opt.slack) p.fail(fmt("central_gap: zero velocity %.1f ms after its deadline (slack %.0f ms)", lat * 1e3, p.opt.slack * 1e3));
  // The controllers get an EStop (not latched on the host) only once the
  // controlled stop has ramped to zero.
  bool estop_after_zero = false;
  for (std::size_t i = m; i < p.commands.size(); ++i) {
    if (!p.commands[i].estop_frame) continue;
    if (i < z) {
      p.fail("central_gap: an EStop frame before the controlled stop reached zero");
      break;
    }
    estop_after_zero = true;
  }
  if (!estop_after_zero) p.fail("central_gap: no EStop frame once the controlled stop reached zero");
  p.send_hb = true;
  const double t_back = p.now();
  if (!p.runUntil([&] { return p.moving(0.2); }, 3.0 + p.opt.slack)) {
    return p.fail("central_gap: did not drive again after heartbeats returned (no reset sent); estop_state '" + p.estop.text + "'");
  }
  p.metric("central_gap_resume_s", p.now() - t_back);
}

// Stop zone: scan points in it stop the robot by the deadline without an
// EStop frame or a latch; forward motion stays blocked while it is
// occupied; the robot drives again by itself once it is clear (no reset).
void scanZone(Probe& p) {
  p.send_scan = true;
  p.runFor(0.5);
  const std::size_t m = p.mark();
  const double t = p.now();
  const core::Pose2& r = p.world.pose();
  p.discs = {core::Circle{r.apply(core::Vec2(p.cfg.control.stop_zone.front + 0.25, 0.0)), 0.08}};
  const double due = t + 0.1 + 1.0 / p.cfg.control.rate_hz;  // a scan period + a tick
  if (!p.runUntil([&] { return p.firstZeroSince(m) < p.commands.size(); },
                  std::max(0.0, due - p.now()) + p.opt.slack + 1.0)) {
    p.discs.clear();
    return p.fail("scan_zone: no zero-velocity frame after the zone was occupied");
  }
  const std::size_t z = p.firstZeroSince(m);
  const double lat = p.commands[z].t - due;
  p.metric("scan_zone_latency_s", lat);
  p.note(fmt("scan_zone: zero-velocity frame %.3f ms after the deadline", lat * 1e3));
  if (lat > p.opt.slack) p.fail(fmt("scan_zone: zero velocity %.1f ms after its deadline", lat * 1e3));
  if (!p.runUntil([&] { return p.estop.valid && p.estop.active && (p.estop.reasons & kReasonScanInZone); }, 1.0 + p.opt.slack)) {
    p.fail("scan_zone: estop_state does not report the zone (got '" + p.estop.text + "')");
  }
  p.runFor(1.0);  // still occupied: FOLLOW (forward) stays blocked
  if (const std::size_t n = p.nonZeroSince(z + 1); n > 0) {
    p.fail(fmt("scan_zone: %.0f non-zero velocity frames while the zone was occupied", static_cast<double>(n)));
  }
  for (std::size_t i = m; i < p.commands.size(); ++i) {
    if (p.commands[i].estop_frame) {
      p.fail("scan_zone: an EStop frame for a zone stop (must not latch)");
      break;
    }
  }
  if (p.estop.text.rfind("e-stop at", 0) == 0) p.fail("scan_zone: latched: " + p.estop.text);
  p.discs.clear();
  const double t_clear = p.now();
  if (!p.runUntil([&] { return p.moving(0.2); }, 3.0 + p.opt.slack)) {
    return p.fail("scan_zone: did not drive again once the zone was clear (no reset sent); estop_state '" + p.estop.text + "'");
  }
  p.metric("scan_zone_clear_to_drive_s", p.now() - t_clear);
}

void runScenario(Probe& p, const std::string& name) {
  const SupervisorParams& sp = p.cfg.control.supervisor;
  const auto stopAndResume = [&](bool& flag) {
    return std::pair<std::function<void()>, std::function<void()>>([&flag] { flag = false; }, [&flag] { flag = true; });
  };
  if (name == "drive-straight") return driveStraight(p);
  if (name == "drive-curve") return driveCurve(p);
  if (name == "odrive-startup") return odriveStartup(p);
  if (name == "latency") return latency(p);
  if (name == "coord") return coord(p);
  if (!start(p)) return;
  if (name == "central-lost") {
    auto [off, on] = stopAndResume(p.send_hb);
    return tripLatchReset(p, {kReasonCentralLost, "central_lost", off, [&] { return p.last_hb_sent; },
                              sp.central_timeout, on, sp.central_grace});
  }
  if (name == "central-gap") return centralGap(p);
  if (name == "plan-stale") {
    auto [off, on] = stopAndResume(p.send_plan);
    return tripLatchReset(p, {kReasonPlanStale, "plan_stale", off, [&] { return p.last_plan_sent; }, sp.plan_timeout, on});
  }
  if (name == "pose-stale") {
    auto [off, on] = stopAndResume(p.send_pose);
    return tripLatchReset(p, {kReasonPoseStale, "pose_stale", off, [&] { return p.last_pose_sent; }, sp.pose_timeout, on});
  }
  if (name == "external") {
    double t = 0.0;
    return tripLatchReset(p, {kReasonExternal, "external", [&] { t = p.now(); p.publishEstop(true); },
                              [&] { return t; }, 0.0, [] {}});
  }
  if (name == "motor-lost") {
    if (p.opt.motor_pid <= 0) return p.fail("motor-lost needs --motor-pid PID (the motor simulator)");
    const int pid = p.opt.motor_pid;
    return tripLatchReset(p, {kReasonMotorLost, "motor_lost", [pid] { ::kill(pid, SIGSTOP); },
                              [&] { return p.world.controllerHeartbeatT(); }, sp.motor_timeout,
                              [pid] { ::kill(pid, SIGCONT); }});
  }
  if (name == "motor-fault") {
    // --trigger-cmd puts the controller into fault (e.g. kill -USR1 <pecman-motor-sim>);
    // the reset's ClearFaults command clears it, --recover-cmd (optional) runs before that.
    if (p.opt.trigger_cmd.empty()) return p.fail("motor-fault needs --trigger-cmd (e.g. 'kill -USR1 <motor-sim pid>')");
    double t = 0.0;
    const auto sh = [&p](const std::string& cmd) {
      if (!cmd.empty() && std::system(cmd.c_str()) != 0) p.fail("command failed: " + cmd);
    };
    return tripLatchReset(p, {kReasonMotorFault, "motor_fault", [&] { t = p.now(); sh(p.opt.trigger_cmd); },
                              [&] { return t; }, 2.0 / p.cfg.control.rate_hz, [&] { sh(p.opt.recover_cmd); }});
  }
  if (name == "bus-down") {
    if (p.opt.trigger_cmd.empty() || p.opt.recover_cmd.empty()) return p.fail("bus-down needs --trigger-cmd and --recover-cmd");
    double t_up = 0.0;
    const std::size_t m = p.mark();
    if (std::system(p.opt.trigger_cmd.c_str()) != 0) return p.fail("--trigger-cmd failed: " + p.opt.trigger_cmd);
    p.runFor(0.5);
    if (std::system(p.opt.recover_cmd.c_str()) != 0) return p.fail("--recover-cmd failed: " + p.opt.recover_cmd);
    t_up = p.now();
    // The first frame after the bus is back must already command zero velocity.
    if (!p.runUntil([&] { return p.mark() > m && p.commands.back().t >= t_up; }, 1.0 + p.opt.slack)) {
      return p.fail("bus_down: no host frame after the bus came back");
    }
    std::size_t first = m;
    while (first < p.commands.size() && p.commands[first].t < t_up) ++first;
    if (first < p.commands.size() && !p.commands[first].zero()) p.fail("bus_down: first frame after the bus came back is not zero velocity");
    return tripLatchReset(p, {kReasonBusDown, "bus_down", [] {}, [t_up] { return t_up; },
                              2.0 / p.cfg.control.rate_hz, [] {}});
  }
  if (name == "scan-zone") return scanZone(p);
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
      "drive-straight", "drive-curve", "odrive-startup", "central-lost", "central-gap", "plan-stale", "pose-stale",
      "motor-lost", "motor-fault", "bus-down", "external", "scan-zone", "obstacles", "latency", "coord"};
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
