#include "tools/motor-sim/motor_sim.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace pecman::motorsim {

namespace native = can::native;
namespace odrive = can::odrive;

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kAmpsPerRadS2 = 0.02;  // rough current per unit wheel acceleration

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::string secs(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", v);
  return buf;
}

std::uint32_t odriveErrorFor(native::FaultCode c) {
  switch (c) {
    case native::FaultCode::kOvercurrent: return odrive::kErrorDcBusOverCurrent;
    case native::FaultCode::kOvertemperature: return odrive::kErrorMotorOverTemp;
    default: return odrive::kErrorCurrentLimitViolation;
  }
}

}  // namespace

core::Result<native::FaultCode> parseFaultName(std::string_view name) {
  using F = native::FaultCode;
  for (F f : {F::kOvercurrent, F::kOvervoltage, F::kUndervoltage, F::kOvertemperature, F::kEncoder,
              F::kInternal}) {
    if (name == native::toString(f)) return f;
  }
  return core::makeError("fault '" + std::string(name) +
                         "': expected overcurrent, overvoltage, undervoltage, overtemperature, "
                         "encoder or internal");
}

core::Result<std::vector<ScheduledEvent>> parseSchedule(std::string_view text,
                                                        std::string_view source) {
  std::vector<ScheduledEvent> out;
  int line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<std::string_view> words;
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      if (j > i) words.push_back(line.substr(i, j - i));
      i = j;
    }
    if (words.empty()) continue;
    const auto bad = [&](const std::string& what) {
      return core::makeError(std::string(source) + ":" + std::to_string(line_no) + ": " + what);
    };
    ScheduledEvent e;
    const auto [p, ec] = std::from_chars(words[0].data(), words[0].data() + words[0].size(), e.t);
    if (ec != std::errc() || p != words[0].data() + words[0].size() || !std::isfinite(e.t) ||
        e.t < 0.0) {
      return bad("expected a time >= 0 [s] first, got '" + std::string(words[0]) + "'");
    }
    const std::string_view what = words.size() > 1 ? words[1] : std::string_view{};
    if (what == "fault" && words.size() == 3) {
      const auto f = parseFaultName(words[2]);
      if (!f) return bad(f.error().message);
      e.kind = EventKind::kFault;
      e.fault = *f;
    } else if (what == "clear" && words.size() == 2) {
      e.kind = EventKind::kClear;
    } else if (what == "silent" && words.size() == 2) {
      e.kind = EventKind::kSilent;
    } else if (what == "resume" && words.size() == 2) {
      e.kind = EventKind::kResume;
    } else {
      return bad("expected 'T fault KIND', 'T clear', 'T silent' or 'T resume'");
    }
    out.push_back(e);
  }
  return out;
}

core::Result<void> MotorSimParams::validate() const {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  const struct {
    const char* name;
    double v;
  } fields[] = {{"command_timeout", command_timeout}, {"heartbeat_period", heartbeat_period},
                {"feedback_period", feedback_period}, {"tau", tau},
                {"max_wheel_speed", max_wheel_speed}, {"gear_ratio", gear_ratio}};
  for (const auto& f : fields) {
    if (!positive(f.v)) {
      return core::makeError(std::string("motor-sim ") + f.name + " = " + std::to_string(f.v) +
                             ": expected a finite value > 0");
    }
  }
  if (native_node < 1 || native_node > native::kMaxNode) {
    return core::makeError("motor-sim node = " + std::to_string(native_node) + ": expected 1..15");
  }
  if (odrive_left_node > odrive::kMaxNode || odrive_right_node > odrive::kMaxNode ||
      odrive_left_node == odrive_right_node) {
    return core::makeError("motor-sim ODrive nodes: expected two different nodes in 0..63");
  }
  return {};
}

MotorSim::MotorSim(const MotorSimParams& p) : p_(p) {
  std::stable_sort(p_.schedule.begin(), p_.schedule.end(),
                   [](const ScheduledEvent& a, const ScheduledEvent& b) { return a.t < b.t; });
}

std::vector<SimEvent> MotorSim::drainEvents() {
  std::vector<SimEvent> out;
  out.swap(events_);
  return out;
}

void MotorSim::log(double t, std::string text) { events_.push_back(SimEvent{t, std::move(text)}); }

void MotorSim::injectFault(double t, native::FaultCode code) {
  if (p_.profile == can::Profile::kODrive) {
    for (Axis& a : axis_) {
      a.error |= odriveErrorFor(code);
      a.state = odrive::AxisState::kIdle;
    }
  } else {
    state_ = native::NodeState::kFault;
    fault_ = code;
    pending_fault_frame_ = true;
  }
  log(t, std::string("fault injected: ") + native::toString(code));
}

void MotorSim::clearFaults(double t) {
  if (p_.profile == can::Profile::kODrive) {
    for (Axis& a : axis_) a.error = 0;
  } else if (state_ == native::NodeState::kFault) {
    state_ = native::NodeState::kIdle;
    fault_ = native::FaultCode::kNone;
  }
  log(t, "faults cleared");
}

void MotorSim::runSchedule(double t) {
  while (next_event_ < p_.schedule.size() && p_.schedule[next_event_].t <= t) {
    const ScheduledEvent& e = p_.schedule[next_event_++];
    switch (e.kind) {
      case EventKind::kFault: injectFault(t, e.fault); break;
      case EventKind::kClear: clearFaults(t); break;
      case EventKind::kSilent: silent_ = true; log(t, "silent: no frames in or out"); break;
      case EventKind::kResume: silent_ = false; log(t, "resumed talking"); break;
    }
  }
}

void MotorSim::onFrame(double t, const can::CanFrame& f) {
  if (silent_) return;
  const can::Decoded d = can::decodeAny(f, p_.profile);
  if (p_.profile == can::Profile::kODrive) {
    onODrive(t, d);
  } else {
    onNative(t, d);
  }
}

void MotorSim::onNative(double t, const can::Decoded& d) {
  using S = native::NodeState;
  if (const auto* c = std::get_if<native::WheelCommand>(&d); c && c->node == p_.native_node) {
    if (state_ == S::kEStop || state_ == S::kFault) return;
    last_cmd_t_ = t;
    timeout_reported_ = false;
    const S next = c->mode == 1 ? S::kRunning : S::kIdle;
    if (next != state_) log(t, std::string("state ") + native::toString(state_) + " -> " + native::toString(next));
    state_ = next;
    wheel_[0].target = c->mode == 1 ? c->left : 0.0;
    wheel_[1].target = c->mode == 1 ? c->right : 0.0;
  } else if (const auto* e = std::get_if<native::EStop>(&d)) {
    if (e->active && state_ != S::kEStop && state_ != S::kFault) {
      state_ = S::kEStop;
      log(t, "e-stop from node " + std::to_string(e->source_node) + " (reasons " + hex(e->reasons) +
                 "): wheels to zero");
    } else if (!e->active && state_ == S::kEStop) {
      state_ = S::kIdle;
      log(t, "e-stop released");
    }
  } else if (const auto* dc = std::get_if<native::DriveControl>(&d); dc && dc->node == p_.native_node) {
    if (dc->command == native::DriveCommand::kClearFaults) clearFaults(t);
    if (dc->command == native::DriveCommand::kDisable && state_ == S::kRunning) state_ = S::kIdle;
  }
}

void MotorSim::onODrive(double t, const can::Decoded& d) {
  const auto axisOf = [&](std::uint8_t node) {
    return node == p_.odrive_left_node ? 0 : node == p_.odrive_right_node ? 1 : -1;
  };
  if (const auto* m = std::get_if<odrive::SetInputVel>(&d)) {
    const int a = axisOf(m->node);
    if (a < 0 || axis_[a].state != odrive::AxisState::kClosedLoopControl) return;
    axis_[a].target_rev_s = std::isfinite(m->vel) ? static_cast<double>(m->vel) : 0.0;
    axis_[a].last_cmd_t = t;
  } else if (const auto* s = std::get_if<odrive::SetAxisState>(&d)) {
    const int a = axisOf(s->node);
    if (a < 0) return;
    if (s->state == odrive::AxisState::kClosedLoopControl) {
      if (axis_[a].error != 0) {
        log(t, "axis " + std::to_string(a) + ": closed loop refused, error " + hex(axis_[a].error));
        return;
      }
      if (axis_[a].state != s->state) log(t, "axis " + std::to_string(a) + ": closed loop");
      axis_[a].state = s->state;
      axis_[a].last_cmd_t = t;
      axis_[a].target_rev_s = 0.0;
    } else if (s->state == odrive::AxisState::kIdle) {
      axis_[a].state = s->state;
    }
  } else if (const auto* e = std::get_if<odrive::Estop>(&d)) {
    const int a = axisOf(e->node);
    if (a < 0) return;
    axis_[a].error |= odrive::kErrorEstopRequested;
    axis_[a].state = odrive::AxisState::kIdle;
    log(t, "axis " + std::to_string(a) + ": estop");
  } else if (const auto* c = std::get_if<odrive::ClearErrors>(&d)) {
    const int a = axisOf(c->node);
    if (a < 0) return;
    if (axis_[a].error != 0) log(t, "axis " + std::to_string(a) + ": errors " + hex(axis_[a].error) + " cleared");
    axis_[a].error = 0;
  }
}

void MotorSim::checkTimeout(double t) {
  if (p_.profile == can::Profile::kODrive) {
    for (int a = 0; a < 2; ++a) {
      Axis& ax = axis_[a];
      if (ax.state == odrive::AxisState::kClosedLoopControl && t - ax.last_cmd_t > p_.command_timeout) {
        ax.error |= odrive::kErrorWatchdogExpired;
        ax.state = odrive::AxisState::kIdle;
        log(t, "axis " + std::to_string(a) + ": watchdog expired (no Set_Input_Vel for " +
                   secs(t - ax.last_cmd_t) + ")");
      }
    }
    return;
  }
  if (state_ == native::NodeState::kRunning && t - last_cmd_t_ > p_.command_timeout) {
    state_ = native::NodeState::kTimeout;
    if (!timeout_reported_) {
      timeout_reported_ = true;
      pending_fault_frame_ = true;
      log(t, "command timeout (" + secs(t - last_cmd_t_) + " without WheelCommand): wheels to zero");
    }
  }
}

bool MotorSim::driving(int w) const {
  if (p_.profile == can::Profile::kODrive) return axis_[w].state == odrive::AxisState::kClosedLoopControl;
  return state_ == native::NodeState::kRunning;
}

void MotorSim::integrate(double dt) {
  if (!(dt > 0.0)) return;
  const double alpha = 1.0 - std::exp(-dt / p_.tau);
  for (int w = 0; w < 2; ++w) {
    WheelSim& ws = wheel_[w];
    double target = 0.0;
    if (driving(w)) {
      if (p_.profile == can::Profile::kODrive) {
        const int sign = w == 0 ? p_.left_sign : p_.right_sign;
        target = axis_[w].target_rev_s * kTwoPi / p_.gear_ratio * sign;
      } else {
        target = ws.target;
      }
    }
    target = std::clamp(target, -p_.max_wheel_speed, p_.max_wheel_speed);
    const double dv = (target - ws.vel) * alpha;
    ws.current = kAmpsPerRadS2 * dv / dt;
    ws.pos += (ws.vel + 0.5 * dv) * dt;
    ws.vel += dv;
  }
}

std::size_t MotorSim::emit(double t, std::span<can::CanFrame> out) {
  std::size_t n = 0;
  if (pending_fault_frame_) {
    const native::FaultCode code = state_ == native::NodeState::kFault ? fault_ : native::FaultCode::kCommandTimeout;
    out[n++] = native::encode(native::Fault{p_.native_node, code, 0xFF, 0});
    pending_fault_frame_ = false;
  }
  const bool odr = p_.profile == can::Profile::kODrive;
  const std::uint8_t nodes[2] = {p_.odrive_left_node, p_.odrive_right_node};
  if (t >= next_hb_) {
    next_hb_ = t - next_hb_ < p_.heartbeat_period ? next_hb_ + p_.heartbeat_period : t + p_.heartbeat_period;
    if (odr) {
      for (int a = 0; a < 2; ++a) {
        out[n++] = odrive::encode(odrive::Heartbeat{nodes[a], axis_[a].error, axis_[a].state, 0, false});
      }
    } else {
      std::uint8_t flags = 0;
      if (state_ == native::NodeState::kTimeout) flags |= native::kHeartbeatFlagTimeout;
      if (state_ == native::NodeState::kEStop) flags |= native::kHeartbeatFlagEStop;
      out[n++] = native::encode(native::Heartbeat{p_.native_node, state_, fault_, hb_counter_++, flags});
    }
  }
  if (t >= next_fb_) {
    next_fb_ = t - next_fb_ < p_.feedback_period ? next_fb_ + p_.feedback_period : t + p_.feedback_period;
    if (odr) {
      for (int a = 0; a < 2; ++a) {
        const double k = p_.gear_ratio / kTwoPi * (a == 0 ? p_.left_sign : p_.right_sign);
        out[n++] = odrive::encode(odrive::EncoderEstimates{nodes[a], static_cast<float>(wheel_[a].pos * k),
                                                           static_cast<float>(wheel_[a].vel * k)});
      }
    } else {
      const auto raw = [](double pos) {
        const auto ticks = static_cast<long long>(std::llround(pos / native::kPosLsb));
        return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<unsigned long long>(ticks)));
      };
      out[n++] = native::encode(native::Encoder{p_.native_node, raw(wheel_[0].pos), raw(wheel_[1].pos)});
      out[n++] = native::encode(native::WheelState{p_.native_node, wheel_[0].vel, wheel_[1].vel,
                                                   wheel_[0].current, wheel_[1].current});
    }
  }
  return n;
}

std::size_t MotorSim::step(double t, std::span<can::CanFrame> out) {
  if (out.size() < kMaxFrames) return 0;
  const double dt = started_ ? std::max(0.0, t - last_t_) : 0.0;
  started_ = true;
  last_t_ = t;
  runSchedule(t);
  checkTimeout(t);
  integrate(dt);
  if (silent_) return 0;
  return emit(t, out);
}

}  // namespace pecman::motorsim
