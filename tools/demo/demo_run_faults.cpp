// Run: fault injection and measurement, the operator's resets, progress
// lines, and the end of a run (shutdown, metrics, pictures).
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "shared/core/fleet_types.hpp"
#include "tools/demo/demo_render.hpp"
#include "tools/demo/demo_run_impl.hpp"

namespace pecman::demo {

namespace {
constexpr double kEstopLimit = 0.150;  // [s] contract: central lost -> e-stop
constexpr std::uint32_t kCentralLostBit = 0x002;
constexpr std::uint32_t kMotorLostBit = 0x020;
constexpr std::uint32_t kZoneBits = 0x018;  // obstacle or scan points in the stop zone
constexpr double kRecoveryTimeout = 40.0;  // [s] restart faults: give up waiting after this
}  // namespace

void Run::fireFault(FaultState& f) {
  f.fired = true;
  f.t_mono = monoNow();
  f.t_real = realNow();
  f.result = {{"fault", f.spec.text}, {"at_s", f.t_mono - t_go_}};
  const ObserverView v = observer_->view();
  for (const RobotView& r : v.robots) f.pos_settled.push_back(r.pose.position());
  const std::string robot = f.robot < w_.robots.size() ? w_.robots[f.robot].name : "";
  const std::size_t central = childOf("central");
  switch (f.spec.kind) {
    case FaultSpec::Kind::kKillCentral:
      children_.signal(central, SIGKILL, true);
      children_[central].fault_killed = true;
      break;
    case FaultSpec::Kind::kStartCentral:
      if (children_[central].pid > 0) break;
      if (o_.patrol) republish_at_ = {f.t_mono + 3.0, f.t_mono + 6.0};
      if (auto r = children_.restart(central); !r) failure_ = r.error().message;
      break;
    case FaultSpec::Kind::kRestartCentral:
      if (o_.patrol) republish_at_ = {f.t_mono + 3.0, f.t_mono + 6.0};
      children_.signal(central, SIGTERM, true);
      if (!children_.waitExit(central, 3.0)) children_.signal(central, SIGKILL, true);
      children_.waitExit(central, 2.0);
      if (auto r = children_.restart(central); !r) failure_ = r.error().message;
      break;
    case FaultSpec::Kind::kKillOnboard: {
      const std::size_t c = childOf("onboard-" + robot);
      children_.signal(c, SIGKILL, true);
      children_.waitExit(c, 2.0);
      if (auto r = children_.restart(c); !r) failure_ = r.error().message;
      break;
    }
    case FaultSpec::Kind::kStopMotor: children_.signal(childOf("motor-" + robot), SIGSTOP, false); break;
    case FaultSpec::Kind::kContMotor: children_.signal(childOf("motor-" + robot), SIGCONT, false); break;
  }
  say("fault at %.1f s: %s", f.t_mono - t_go_, f.spec.text.c_str());
}

void Run::measureCentralKill(FaultState& f, const ObserverView& v, double age) {
  if (!f.settled && age >= 0.5) {
    f.settled = true;
    for (std::size_t i = 0; i < v.robots.size(); ++i) f.pos_settled[i] = v.robots[i].pose.position();
  }
  if (age < o_.fault_hold) return;
  nlohmann::json per = nlohmann::json::object();
  bool all_ok = true;
  double worst = 0.0;
  for (std::size_t i = 0; i < w_.robots.size(); ++i) {
    const RobotView& r = v.robots[i];
    double can_latency = -1.0;
    std::uint32_t reasons = 0;
    for (const EstopOnset& e : can_->onsets(i)) {
      if (e.t >= f.t_mono) {
        can_latency = e.t - f.t_mono;
        reasons = e.reasons;
        break;
      }
    }
    const double dds_latency = r.latched_t >= f.t_real ? r.latched_t - f.t_real : -1.0;
    const double moved = (r.pose.position() - f.pos_settled[i]).norm();
    const bool stopped = r.estop_latched && (r.estop_reasons & kCentralLostBit) && moved < 0.05;
    const bool ok = can_latency >= 0 && (reasons & kCentralLostBit) && stopped;
    all_ok = all_ok && ok;
    if (can_latency > worst) worst = can_latency;
    per[w_.robots[i].name] = {{"estop_can_latency_ms", can_latency >= 0 ? nlohmann::json(can_latency * 1e3) : nlohmann::json(nullptr)},
                              {"estop_state_dds_latency_ms", dds_latency >= 0 ? nlohmann::json(dds_latency * 1e3) : nlohmann::json(nullptr)},
                              {"can_reasons", reasons},
                              {"estop_text", r.estop_text},
                              {"moved_after_settle_m", moved},
                              {"stayed_stopped", stopped},
                              {"within_150ms", can_latency >= 0 && can_latency <= kEstopLimit}};
  }
  f.result["robots"] = per;
  f.result["hold_s"] = o_.fault_hold;
  f.result["worst_can_latency_ms"] = worst * 1e3;
  f.result["pass"] = all_ok;
  f.finished = true;
  say("kill-central: every robot e-stopped: %s, worst kill -> EStop frame %.1f ms", all_ok ? "yes" : "NO", worst * 1e3);
}

bool Run::heldByTraffic(const RobotView& r, double since) const {
  if (r.estop_latched || r.plan_t <= since) return false;  // latched, or no plan from the new central yet
  // No path for now (another robot in the only way): it stands on the
  // central's word, as in a fault-free fleet.
  if (r.plan_empty) return true;
  const bool plan_to_goal = (r.plan_end - r.goal).norm() <= w_.goal_tolerance;
  const bool zone_only = r.estop_active && (r.estop_reasons & kZoneBits) != 0 &&
                         (r.estop_reasons & ~kZoneBits) == 0;
  const bool king_hold = !r.estop_active && r.coord_mode == static_cast<int>(core::CoordMode::kHold);
  return plan_to_goal && (zone_only || king_hold);
}

void Run::measureFault(FaultState& f, const ObserverView& v) {
  const double age = monoNow() - f.t_mono;
  const std::size_t i = f.robot;
  switch (f.spec.kind) {
    case FaultSpec::Kind::kKillCentral: measureCentralKill(f, v, age); return;
    case FaultSpec::Kind::kStopMotor: {
      if (age < o_.fault_hold) return;
      double lat = -1.0;
      std::uint32_t reasons = 0;
      // The first frame after the fault that names the motor (the robot may
      // already have been latched for another reason on a loaded host).
      for (const EstopOnset& e : can_->onsets(i)) {
        if (e.t >= f.t_mono && (e.reasons & kMotorLostBit)) {
          lat = e.t - f.t_mono;
          reasons = e.reasons;
          break;
        }
      }
      const RobotView& r = v.robots[i];
      const bool ok = lat >= 0 && (reasons & kMotorLostBit) && r.estop_latched && (r.estop_reasons & kMotorLostBit);
      f.result.update({{"robot", w_.robots[i].name},
                       {"estop_can_latency_ms", lat >= 0 ? nlohmann::json(lat * 1e3) : nlohmann::json(nullptr)},
                       {"can_reasons", reasons},
                       {"estop_state_reasons", r.estop_reasons},
                       {"estop_text", r.estop_text},
                       {"pass", ok}});
      f.finished = true;
      say("stop-motor %s: e-stop %s after %.0f ms, reason '%s'", w_.robots[i].name.c_str(), ok ? "seen" : "NOT seen",
          lat * 1e3, r.estop_text.c_str());
      return;
    }
    case FaultSpec::Kind::kKillOnboard: {
      // Moving again: >= 0.3 m from where it was 1 s after the new onboard's
      // first heartbeat (by then the coasting after the kill is over).
      const RobotView& r = v.robots[i];
      if (!f.result.contains("onboard_up_after_s") && r.robot_hb_t > f.t_real + 0.05) {
        f.result["onboard_up_after_s"] = r.robot_hb_t - f.t_real;
        f.settle_at = monoNow() + 1.0;
      }
      if (f.settle_at > 0 && !f.settled && monoNow() >= f.settle_at) {
        f.settled = true;
        f.pos_settled[i] = r.pose.position();
      }
      const double moved = (r.pose.position() - f.pos_settled[i]).norm();
      if (f.settled && (moved >= 0.3 || r.reached_t > 0)) {
        f.result["moving_again_after_s"] = age;
        f.result["pass"] = true;
        f.finished = true;
        say("kill-onboard %s: new onboard up after %.2f s, moving again after %.1f s", w_.robots[i].name.c_str(),
            f.result["onboard_up_after_s"].get<double>(), age);
      }
      break;
    }
    case FaultSpec::Kind::kStartCentral:
    case FaultSpec::Kind::kRestartCentral:
    case FaultSpec::Kind::kContMotor: {
      // Resumed: central beats again (a beat 0.3 s after the fault is the new
      // one's) and every robot is unlatched and has driven >= 0.3 m since
      // 1 s after that beat (or is at its goal).
      const bool central_fault = f.spec.kind != FaultSpec::Kind::kContMotor;
      if (f.settle_at < 0 && (!central_fault || v.central_hb_t > f.t_real + 0.3)) {
        if (central_fault) f.result["heartbeat_after_s"] = v.central_hb_t - f.t_real;
        // The operator re-sends the current goals as soon as the new central
        // beats (it starts from its config's goals), and twice more in case
        // its goal readers were not matched yet.
        if (central_fault && o_.patrol) republish_at_ = {monoNow() + 0.2, monoNow() + 1.5, monoNow() + 4.0};
        f.settle_at = monoNow() + 1.0;
      }
      if (f.settle_at > 0 && !f.settled && monoNow() >= f.settle_at) {
        f.settled = true;
        for (std::size_t k = 0; k < v.robots.size(); ++k) f.pos_settled[k] = v.robots[k].pose.position();
      }
      // Every robot driving again (or at its goal); and the weaker "in
      // control": each robot drives again or stands for traffic
      // (heldByTraffic). Fault-free stretches of a busy fleet have such
      // waits too (tools/soak_report.py gives that baseline).
      bool resumed = f.settled, in_control = f.settled;
      const double new_beat = f.t_real + f.result.value("heartbeat_after_s", 0.0);
      for (std::size_t k = 0; k < v.robots.size() && in_control; ++k) {
        const RobotView& r = v.robots[k];
        const bool drives = r.reached_t > 0 || (!r.estop_active && (r.pose.position() - f.pos_settled[k]).norm() >= 0.3);
        resumed = resumed && drives;
        in_control = drives || heldByTraffic(r, new_beat);
      }
      if (in_control && !f.result.contains("fleet_in_control_after_s")) f.result["fleet_in_control_after_s"] = age;
      if (resumed) {
        f.result["fleet_resumed_after_s"] = age;
        f.result["pass"] = true;
        f.finished = true;
        say("%s: every robot driving again (or at its goal) after %.1f s (in control after %.1f s)",
            f.spec.text.c_str(), age, f.result["fleet_in_control_after_s"].get<double>());
      }
      break;
    }
  }
  if (!f.finished && age > kRecoveryTimeout) {
    f.result["pass"] = false;
    f.result["timed_out_s"] = kRecoveryTimeout;
    f.finished = true;
    say("%s: no recovery within %.0f s", f.spec.text.c_str(), kRecoveryTimeout);
  }
}

void Run::patrol(const ObserverView& v) {
  const double now = monoNow();
  legs_.resize(w_.robots.size(), 0);
  for (std::size_t i = 0; i < v.robots.size(); ++i) {
    if (v.robots[i].reached_t < 0) continue;
    ++legs_[i];
    const DemoRobot& r = w_.robots[i];
    const core::Vec2 next = legs_[i] % 2 == 1 ? r.start.position() : r.goal;
    if (auto s = observer_->sendGoal(i, next); !s) say("patrol: %s: %s", r.name.c_str(), s.error().message.c_str());
    if (o_.verbose) say("patrol: %s leg %d done, next goal (%.1f, %.1f)", r.name.c_str(), legs_[i], next.x(), next.y());
  }
  // A restarted central starts from its config's goals: send the current ones again.
  for (double& t : republish_at_) {
    if (t < 0 || now < t) continue;
    t = -1.0;
    for (std::size_t i = 0; i < v.robots.size(); ++i) {
      if (auto s = observer_->sendGoal(i, v.robots[i].goal); !s) say("patrol: %s", s.error().message.c_str());
    }
  }
  facts_.patrol_legs = legs_;
}

bool Run::terminalFaultsDone() const {
  bool terminal = false;
  for (std::size_t k = 0; k < faults_.size(); ++k) {
    const FaultSpec& a = faults_[k].spec;
    if (!faults_[k].finished) return false;
    bool undone = false;
    for (std::size_t j = 0; j < faults_.size(); ++j) {
      const FaultSpec& b = faults_[j].spec;
      if (b.at < a.at) continue;
      if (a.kind == FaultSpec::Kind::kKillCentral &&
          (b.kind == FaultSpec::Kind::kStartCentral || b.kind == FaultSpec::Kind::kRestartCentral)) undone = true;
      if (a.kind == FaultSpec::Kind::kStopMotor && b.kind == FaultSpec::Kind::kContMotor && b.robot == a.robot) undone = true;
    }
    const bool kind_terminal = a.kind == FaultSpec::Kind::kKillCentral || a.kind == FaultSpec::Kind::kStopMotor;
    terminal = terminal || (kind_terminal && !undone);
  }
  return terminal;
}

void Run::operatorResets(const ObserverView& v) {
  const double now = monoNow(), real = realNow();
  for (std::size_t i = 0; i < v.robots.size(); ++i) {
    const RobotView& r = v.robots[i];
    if (!r.estop_latched || real - r.latched_t < o_.auto_reset_delay || now - last_reset_[i] < 2.5) continue;
    last_reset_[i] = now;
    if (auto s = observer_->requestReset(i); !s) {
      say("operator: reset request for %s failed: %s", w_.robots[i].name.c_str(), s.error().message.c_str());
      continue;
    }
    ++facts_.resets_sent;
    ++facts_.resets_per_robot[i];
    if (o_.verbose) say("operator: reset request for %s (%s)", w_.robots[i].name.c_str(), r.estop_text.c_str());
  }
}

void Run::progress(const ObserverView& v, bool force) {
  const double now = monoNow();
  if (!force && now - last_progress_ < 5.0) return;
  last_progress_ = now;
  std::string line;
  char buf[160];
  for (std::size_t i = 0; i < v.robots.size(); ++i) {
    const RobotView& r = v.robots[i];
    const double d = (r.pose.position() - w_.robots[i].goal).norm();
    const char* state = r.reached_t > 0 ? "at goal" : !r.estop_active ? "driving" : r.estop_latched ? "E-STOP" : "waiting";
    std::snprintf(buf, sizeof buf, "%s%s %.1f m %s", i ? " | " : "", w_.robots[i].name.c_str(), d, state);
    line += buf;
  }
  const std::string king = v.king >= 0 && static_cast<std::size_t>(v.king) < w_.robots.size() ? w_.robots[static_cast<std::size_t>(v.king)].name : "none";
  say("[%6.1f s] %s; King %s; %zu known walls; %d resets", now - t_go_, line.c_str(), king.c_str(), v.known_walls,
      facts_.resets_sent);
}

int Run::finish(int status) {
  say("stopping %zu processes (SIGTERM, then SIGKILL after %.0f s) ...", children_.size(), o_.grace);
  if (t_go_ > 0) facts_.elapsed_s = monoNow() - t_go_;
  if (observer_) facts_.view = observer_->view();
  children_.stopAll(o_.grace);
  if (observer_) observer_->stop();
  if (can_) can_->stop();
  for (const FaultState& f : faults_) {
    if (f.fired) facts_.faults.push_back(f.result);
  }
  bool clean = true;
  for (const Child& c : children_.all()) {
    const bool ok = (c.exit_code == 0 && !c.killed_after_grace) || c.fault_killed;
    clean = clean && ok;
    if (!ok || o_.verbose) {
      say("  %-16s %s%s, stopped in %.0f ms", c.spec.name.c_str(),
          c.exit_signal ? strsignal(c.exit_signal) : ("exit " + std::to_string(c.exit_code)).c_str(),
          c.killed_after_grace ? " (SIGKILL after the grace time)" : "", c.stop_seconds * 1e3);
    }
  }
  if (!clean && status == 0) status = 1;
  if (!w_.robots.empty() && !l_.out.empty()) {
    const nlohmann::json m = buildMetrics(o_, w_, l_, children_, facts_);
    std::ofstream(l_.out + "/metrics.json") << m.dump(2) << "\n";
    if (!o_.headless && t_go_ > 0) {
      say("rendering the picture and the animation ...");
      auto r = renderRun(o_, w_, l_);
      if (!r) say("rendering failed: %s", r.error().message.c_str());
    }
    say("%s: success %s, team time %s s, %d e-stops, %d replans, %d wall collisions", facts_.end_reason.c_str(),
        m["success"].get<bool>() ? "yes" : "no", m["team_time_s"].is_number() ? std::to_string(m["team_time_s"].get<double>()).c_str() : "-",
        m["estops"].get<int>(), m["replans"].get<int>(), m["wall_collisions"].get<int>());
    say("outputs in %s/: metrics.json%s, logs/ (every process), world/ (pecman-world --record), record/ (DDS), config/",
        l_.out.c_str(), o_.headless ? "" : ", demo.png, demo.mp4");
  }
  cleanup();
  return status;
}

void Run::cleanup() {
  if (!l_.bus_root.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(l_.bus_root, ec);
    l_.bus_root.clear();
  }
}

}  // namespace pecman::demo
