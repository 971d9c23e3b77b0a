#include "tools/sim/fault_options.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pecman::tools {

const char* const kFaultOptionsHelp =
    "Fault injection (docs/RELIABILITY.md): --drop-rate P loses each shared-perception\n"
    "message and each dynamic-obstacle update with probability P (seeded by --seed);\n"
    "--kill-planner [A@]T[,...] stops agent A's planner (default A = 0) at T s: the\n"
    "robot follows its last plan until the onboard e-stop (plan older than\n"
    "--plan-timeout S, default 0.1) stops it; --restart [A@]T[,...] lets it plan again.\n";

namespace {

struct AgentTime {
  int agent;
  double t;
};

std::vector<AgentTime> agentTimes(CliArgs& a, const std::string& name, int agents) {
  std::vector<AgentTime> out;
  for (const std::string& item : a.list(name, {})) {
    const auto at = item.find('@');
    const std::string agent = at == std::string::npos ? "0" : item.substr(0, at);
    const std::string time = at == std::string::npos ? item : item.substr(at + 1);
    char* end = nullptr;
    const long k = std::strtol(agent.c_str(), &end, 10);
    if (agent.empty() || *end != '\0' || k < 0 || k >= agents) {
      throw CliError(name + ": agent '" + agent + "' in '" + item + "' is not an index 0.." + std::to_string(agents - 1));
    }
    const double t = std::strtod(time.c_str(), &end);
    if (time.empty() || *end != '\0' || !std::isfinite(t) || t < 0.0) {
      throw CliError(name + ": time '" + time + "' in '" + item + "' is not a number >= 0 (seconds)");
    }
    out.push_back({static_cast<int>(k), t});
  }
  return out;
}

}  // namespace

sim::FaultConfig parseFaultOptions(CliArgs& a, int agents) {
  sim::FaultConfig f;
  f.drop_rate = a.number("--drop-rate", 0.0);
  if (!(f.drop_rate >= 0.0 && f.drop_rate <= 1.0)) throw CliError("--drop-rate expects a probability in [0, 1]");
  f.plan_timeout = a.number("--plan-timeout", f.plan_timeout);
  if (!(f.plan_timeout > 0.0 && f.plan_timeout <= 60.0)) throw CliError("--plan-timeout expects (0, 60] s");
  for (const AgentTime& k : agentTimes(a, "--kill-planner", agents)) f.kills.push_back({k.agent, k.t, -1.0});
  for (const AgentTime& r : agentTimes(a, "--restart", agents)) {
    bool matched = false;
    for (sim::PlannerKill& k : f.kills) {
      if (k.agent != r.agent || k.restart >= 0.0) continue;
      if (!(r.t > k.at)) throw CliError("--restart " + std::to_string(r.agent) + "@" + std::to_string(r.t) + " is not after its kill");
      k.restart = r.t;
      matched = true;
      break;
    }
    if (!matched) throw CliError("--restart: agent " + std::to_string(r.agent) + " has no --kill-planner to restart from");
  }
  if (auto v = f.validate(static_cast<std::size_t>(agents)); !v) throw CliError(v.error().message);
  return f;
}

std::string describeFaults(const sim::FaultConfig& f) {
  std::string s;
  char buf[96];
  if (f.drop_rate > 0.0) {
    std::snprintf(buf, sizeof buf, "drop %.3g%%", 100.0 * f.drop_rate);
    s += buf;
  }
  for (const sim::PlannerKill& k : f.kills) {
    std::snprintf(buf, sizeof buf, "%splanner %d killed at %.3g s", s.empty() ? "" : ", ", k.agent, k.at);
    s += buf;
    if (k.restart >= 0.0) {
      std::snprintf(buf, sizeof buf, " (restart %.3g s)", k.restart);
      s += buf;
    }
  }
  if (!f.kills.empty()) {
    std::snprintf(buf, sizeof buf, ", e-stop after %.3g s without a plan", f.plan_timeout);
    s += buf;
  }
  return s;
}

}  // namespace pecman::tools
