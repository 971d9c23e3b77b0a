#include "onboard/core/estop_supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace pecman::onboard {
namespace {

// Stale if never seen, older than the timeout, or in the future by more than
// the timeout (a clock jump must not hide a dead source).
bool stale(double t, double stamp, double timeout) {
  if (!std::isfinite(stamp)) return true;
  const double age = t - stamp;
  return !(age <= timeout) || age < -timeout;
}

std::uint32_t lowestBit(std::uint32_t m) { return m & (~m + 1); }

// The graded sources' words while they only stop the robot.
const char* stopName(std::uint32_t reason) {
  switch (reason) {
    case kReasonPlanStale: return "no fresh plan";
    case kReasonCentralLost: return "central heartbeat late";
    case kReasonMotorLost: return "motor controller heartbeat late";
    default: return reasonName(reason);
  }
}

}  // namespace

const char* reasonName(std::uint32_t reasons) {
  switch (lowestBit(reasons)) {
    case kReasonNone: return "none";
    case kReasonPlanStale: return "plan stale";
    case kReasonCentralLost: return "central heartbeat lost";
    case kReasonPoseStale: return "pose stale";
    case kReasonObstacleInZone: return "obstacle in stop zone";
    case kReasonScanInZone: return "scan points in stop zone";
    case kReasonMotorLost: return "motor controller heartbeat lost";
    case kReasonMotorFault: return "motor controller fault";
    case kReasonBusDown: return "CAN bus down";
    case kReasonBusOff: return "CAN bus-off";
    case kReasonExternal: return "external e-stop";
    default: return "unknown";
  }
}

core::Result<void> SupervisorParams::validate() const {
  const struct {
    const char* name;
    double v;
  } timeouts[] = {{"plan_timeout", plan_timeout},
                  {"central_timeout", central_timeout},
                  {"central_grace", central_grace},
                  {"pose_timeout", pose_timeout},
                  {"pose_grace", pose_grace},
                  {"motor_timeout", motor_timeout},
                  {"motor_grace", motor_grace}};
  for (const auto& f : timeouts) {
    if (!std::isfinite(f.v) || f.v <= 0.0) {
      return core::makeError(std::string("supervisor.") + f.name + " = " + std::to_string(f.v) +
                             ": expected a finite timeout > 0 [s]");
    }
  }
  if (!std::isfinite(central_stop_ramp) || central_stop_ramp < 0.0 ||
      central_stop_ramp >= central_timeout) {
    return core::makeError("supervisor.central_stop_ramp = " + std::to_string(central_stop_ramp) +
                           ": expected 0 <= ramp < supervisor.central_timeout [s]");
  }
  const struct {
    const char* grace;
    double v;
    const char* timeout;
    double min;
  } graces[] = {{"central_grace", central_grace, "central_timeout", central_timeout},
                {"motor_grace", motor_grace, "motor_timeout", motor_timeout},
                {"pose_grace", pose_grace, "pose_timeout", pose_timeout}};
  for (const auto& g : graces) {
    if (g.v < g.min) {
      return core::makeError(std::string("supervisor.") + g.grace + " = " + std::to_string(g.v) +
                             ": expected >= supervisor." + g.timeout + " [s]");
    }
  }
  if ((enabled & ~static_cast<std::uint32_t>(kReasonAll)) != 0) {
    return core::makeError("supervisor.enabled = " + std::to_string(enabled) +
                           ": expected a mask of EStopReason bits (<= " +
                           std::to_string(kReasonAll) + ")");
  }
  return {};
}

EStopSupervisor::EStopSupervisor(const SupervisorParams& p) : p_(p) {
  std::snprintf(state_.text.data(), state_.text.size(), "waiting for inputs");
}

std::uint32_t EStopSupervisor::evaluate(double t, const SupervisorInputs& in) const {
  std::uint32_t r = 0;
  if (stale(t, in.central_t, p_.central_grace)) r |= kReasonCentralLost;
  if (stale(t, in.pose_t, p_.pose_grace)) r |= kReasonPoseStale;
  if (stale(t, in.motor_t, p_.motor_grace)) r |= kReasonMotorLost;
  if (in.motor_fault) r |= kReasonMotorFault;
  if (in.bus_down) r |= kReasonBusDown;
  if (in.bus_off) r |= kReasonBusOff;
  if (in.external) r |= kReasonExternal;
  return r & p_.enabled;
}

std::uint32_t EStopSupervisor::evaluateStops(double t, const SupervisorInputs& in) const {
  std::uint32_t r = 0;
  if (in.plan_required && stale(t, in.plan_t, p_.plan_timeout)) r |= kReasonPlanStale;
  if (stale(t, in.central_t, p_.central_timeout - p_.central_stop_ramp)) r |= kReasonCentralLost;
  if (stale(t, in.motor_t, p_.motor_timeout)) r |= kReasonMotorLost;
  if (stale(t, in.pose_t, p_.pose_timeout)) r |= kReasonPoseStale;
  if (in.obstacle_in_zone) r |= kReasonObstacleInZone;
  if (in.scan_in_zone) r |= kReasonScanInZone;
  return r & p_.enabled;
}

double EStopSupervisor::linkScale(double t, const SupervisorInputs& in) const {
  if ((p_.enabled & kReasonCentralLost) == 0) return 1.0;
  if (stale(t, in.central_t, p_.central_timeout)) return 0.0;
  if (p_.central_stop_ramp <= 0.0) return 1.0;
  return std::clamp((p_.central_timeout - (t - in.central_t)) / p_.central_stop_ramp, 0.0, 1.0);
}

const EStopState& EStopSupervisor::step(double t, const SupervisorInputs& in) {
  const std::uint32_t now = evaluate(t, in);
  const std::uint32_t before_reasons = state_.reasons;
  const std::uint32_t before_stopping = state_.stopping;
  const bool before_active = state_.active;
  state_.current = now;
  state_.stopping = evaluateStops(t, in);
  state_.link_scale = linkScale(t, in);
  if (!armed_) {
    state_.reasons = now;
    state_.active = now != 0;
    if (now == 0) armed_ = true;
  } else if (state_.latched) {
    state_.reasons |= now;
  } else if (now != 0) {
    state_.latched = true;
    state_.active = true;
    state_.reasons = now;
    state_.first_reason = lowestBit(now);
    state_.since = t;
  }
  if (state_.reasons != before_reasons || state_.active != before_active ||
      state_.stopping != before_stopping) {
    writeText(t, in);
  }
  return state_;
}

std::uint32_t EStopSupervisor::reset(double t, const SupervisorInputs& in) {
  const std::uint32_t now = evaluate(t, in);
  if (!state_.latched) return 0;
  if (now != 0) return now;
  state_.latched = false;
  state_.active = false;
  state_.reasons = 0;
  state_.current = 0;
  state_.first_reason = 0;
  state_.since = kNever;
  state_.stopping = evaluateStops(t, in);
  state_.link_scale = linkScale(t, in);
  writeText(t, in);
  return 0;
}

std::pair<double, double> EStopSupervisor::sourceAge(std::uint32_t reason, double t, const SupervisorInputs& in,
                                                     bool latch) const {
  switch (reason) {
    case kReasonPlanStale: return {t - in.plan_t, p_.plan_timeout};
    case kReasonCentralLost:
      return {t - in.central_t, latch ? p_.central_grace : p_.central_timeout - p_.central_stop_ramp};
    case kReasonPoseStale: return {t - in.pose_t, latch ? p_.pose_grace : p_.pose_timeout};
    case kReasonMotorLost: return {t - in.motor_t, latch ? p_.motor_grace : p_.motor_timeout};
    default: return {-1.0, -1.0};
  }
}

void EStopSupervisor::writeText(double t, const SupervisorInputs& in) {
  char* buf = state_.text.data();
  const std::size_t n = state_.text.size();
  if (!state_.active && state_.stopping != 0) {
    const std::uint32_t s = state_.stopping;
    const std::uint32_t first = lowestBit(s);
    const auto [age, limit] = sourceAge(first, t, in, /*latch=*/false);
    if (limit >= 0.0 && std::isfinite(age)) {
      std::snprintf(buf, n, "stopping (resumes by itself): %s (%.3f s > %.3f s); stops 0x%03x",
                    stopName(first), age, limit, s);
    } else {
      std::snprintf(buf, n, "stopping (resumes by itself): %s; stops 0x%03x", stopName(first), s);
    }
    return;
  }
  if (!state_.active) {
    std::snprintf(buf, n, "ok");
    return;
  }
  if (!state_.latched) {
    std::snprintf(buf, n, "waiting for inputs: %s (mask 0x%03x)", reasonName(state_.reasons),
                  state_.reasons);
    return;
  }
  // Age of the first reason's source, where it has one.
  const auto [age, limit] = sourceAge(state_.first_reason, t, in, /*latch=*/true);
  if (limit > 0.0 && std::isfinite(age)) {
    std::snprintf(buf, n, "e-stop at t=%.3f: %s (%.3f s > %.3f s); reasons 0x%03x", state_.since,
                  reasonName(state_.first_reason), age, limit, state_.reasons);
  } else if (limit > 0.0) {
    std::snprintf(buf, n, "e-stop at t=%.3f: %s (never received); reasons 0x%03x", state_.since,
                  reasonName(state_.first_reason), state_.reasons);
  } else {
    std::snprintf(buf, n, "e-stop at t=%.3f: %s; reasons 0x%03x", state_.since,
                  reasonName(state_.first_reason), state_.reasons);
  }
}

}  // namespace pecman::onboard
