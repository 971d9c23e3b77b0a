// pecman-onboard-probe: the e-stop and stop scenarios (one source at a
// time: trigger, zero frames by its deadline, then latched and reset, or a
// stop that ends by itself) and the e-stop latency cycles.
#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <optional>
#include <utility>

#include "onboard/app/probe/probe_core.hpp"
#include "onboard/app/probe/probe_scenarios.hpp"

namespace pecman::onboard::probe {
namespace {

struct Trip {
  std::uint32_t reason;    // expected EStopReason bit
  const char* name;
  std::function<void()> trigger;  // takes the source away
  std::function<double()> deadline_ref;  // when the e-stop becomes due (probe clock)
  double timeout;          // configured timeout added to deadline_ref
  std::function<void()> restore;  // brings the source back
  double hold = 0.0;       // keep the source away until deadline_ref + hold (latching point)
};

// Trigger; zero-velocity frames by the source's deadline (+ slack) and
// estop_state naming the reason. The index of the first zero frame, or
// nothing (a failure is recorded, the source restored).
std::optional<std::size_t> expectStop(Probe& p, const Trip& tr) {
  const std::size_t m = p.mark();
  const double t_trig = p.now();
  tr.trigger();
  const double period = 1.0 / p.cfg.control.rate_hz;
  const auto due = [&] { return tr.deadline_ref() + tr.timeout; };
  if (!p.runUntil([&] { return p.firstZeroSince(m) < p.commands.size(); },
                  std::max(0.0, due() - p.now()) + p.opt.slack + 2.0 * period + 1.0)) {
    tr.restore();
    p.fail(std::string(tr.name) + ": no zero-velocity frame after the trigger");
    return std::nullopt;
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
  return z;
}

// The stop, latched after recovery, then reset.
void tripLatchReset(Probe& p, const Trip& tr) {
  const std::optional<std::size_t> z = expectStop(p, tr);
  if (!z) return;
  if (tr.hold > 0.0) {  // a graded source: latched only once hold has passed
    p.runFor(std::max(0.0, tr.deadline_ref() + tr.hold - p.now()) + p.opt.slack);
  }
  tr.restore();
  p.runFor(1.0);  // the source is healthy again: the e-stop must stay latched
  if (const std::size_t n = p.nonZeroSince(*z + 1); n > 0) {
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

// A graded source that only stops: the stop as above, never a latch while
// the source stays away until deadline_ref + hold, and the robot drives
// again by itself once it is restored (no reset sent).
void haltResume(Probe& p, const Trip& tr) {
  if (!expectStop(p, tr)) return;
  p.runFor(std::max(0.0, tr.deadline_ref() + tr.hold - p.now()));
  if (p.estop.text.rfind("e-stop at", 0) == 0) p.fail(std::string(tr.name) + ": latched: " + p.estop.text);
  tr.restore();
  const double t_back = p.now();
  if (!p.runUntil([&] { return p.moving(0.2); }, 3.0 + p.opt.slack)) {
    return p.fail(std::string(tr.name) + ": did not drive again once the source was back (no reset sent); estop_state '" + p.estop.text + "'");
  }
  p.metric(std::string(tr.name) + "_resume_s", p.now() - t_back);
}

// A graded source (stop after its timeout, latch after `grace`): a gap
// shorter than the grace must stop and resume by itself; staying away past
// the grace must latch and need a reset.
void graded(Probe& p, bool gap, double grace, Trip tr) {
  if (gap) {
    tr.hold = 0.5 * (tr.timeout + grace);
    return haltResume(p, tr);
  }
  tr.hold = grace;
  tripLatchReset(p, tr);
}

}  // namespace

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

namespace {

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
// The sources one by one (start() has run; `name` is one of kStopScenarios).
void stopScenario(Probe& p, const std::string& name) {
  const SupervisorParams& sp = p.cfg.control.supervisor;
  const auto stopAndResume = [&](bool& flag) {
    return std::pair<std::function<void()>, std::function<void()>>([&flag] { flag = false; }, [&flag] { flag = true; });
  };
  if (name == "central-lost") {
    auto [off, on] = stopAndResume(p.send_hb);
    return tripLatchReset(p, {kReasonCentralLost, "central_lost", off, [&] { return p.last_hb_sent; },
                              sp.central_timeout, on, sp.central_grace});
  }
  if (name == "central-gap") return centralGap(p);
  if (name == "plan-stale") {  // stops, never latches: resumes with the next plan
    auto [off, on] = stopAndResume(p.send_plan);
    return haltResume(p, {kReasonPlanStale, "plan_stale", off, [&] { return p.last_plan_sent; }, sp.plan_timeout, on,
                          sp.plan_timeout + 2.0});
  }
  if (name == "pose-stale" || name == "pose-gap") {
    auto [off, on] = stopAndResume(p.send_pose);
    return graded(p, name == "pose-gap", sp.pose_grace,
                  {kReasonPoseStale, name == "pose-gap" ? "pose_gap" : "pose_stale", off,
                   [&] { return p.last_pose_sent; }, sp.pose_timeout, on});
  }
  if (name == "external") {
    double t = 0.0;
    return tripLatchReset(p, {kReasonExternal, "external", [&] { t = p.now(); p.publishEstop(true); },
                              [&] { return t; }, 0.0, [] {}});
  }
  if (name == "motor-lost" || name == "motor-gap") {
    // motor-lost: silent beyond motor_grace, latched; motor-gap: silent for
    // less, a stop that ends by itself when the heartbeats return.
    if (p.opt.motor_pid <= 0) return p.fail(name + " needs --motor-pid PID (the motor simulator)");
    const int pid = p.opt.motor_pid;
    return graded(p, name == "motor-gap", sp.motor_grace,
                  {kReasonMotorLost, name == "motor-gap" ? "motor_gap" : "motor_lost", [pid] { ::kill(pid, SIGSTOP); },
                   [&] { return p.world.controllerHeartbeatT(); }, sp.motor_timeout, [pid] { ::kill(pid, SIGCONT); }});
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
}

constexpr const char* kStopScenarios[] = {"central-lost", "central-gap", "plan-stale", "pose-stale", "pose-gap",
                                          "external",     "motor-lost",  "motor-gap",  "motor-fault", "bus-down",
                                          "scan-zone"};

}  // namespace

bool runStopScenario(Probe& p, const std::string& name) {
  if (std::find(std::begin(kStopScenarios), std::end(kStopScenarios), name) == std::end(kStopScenarios)) return false;
  stopScenario(p, name);
  return true;
}

}  // namespace pecman::onboard::probe
