#include "tools/sim/faults.hpp"

#include <cmath>

namespace pecman::sim {

core::Result<void> FaultConfig::validate(std::size_t agents) const {
  if (!(drop_rate >= 0.0 && drop_rate <= 1.0)) {
    return core::makeError("faults.drop_rate " + std::to_string(drop_rate) + ": expected a probability in [0, 1]");
  }
  if (!(plan_timeout > 0.0) || !std::isfinite(plan_timeout)) {
    return core::makeError("faults.plan_timeout " + std::to_string(plan_timeout) + ": expected > 0 s");
  }
  for (const PlannerKill& k : kills) {
    const std::string what = "faults.kill " + std::to_string(k.agent) + "@" + std::to_string(k.at);
    if (k.agent < 0 || static_cast<std::size_t>(k.agent) >= agents) {
      return core::makeError(what + ": agent index outside 0.." + std::to_string(agents) + "-1");
    }
    if (!(k.at >= 0.0) || !std::isfinite(k.at)) return core::makeError(what + ": time must be >= 0 s");
    if (k.restart >= 0.0 && !(k.restart > k.at)) return core::makeError(what + ": the restart must come after the kill");
  }
  return {};
}

FaultInjector::FaultInjector(const FaultConfig& config, std::size_t agents, std::uint64_t seed)
    : config_(config),
      rng_(seed ^ 0xFA017ED5EEDULL),
      stats_(agents),
      last_obstacles_(agents),
      last_plan_(agents, 0.0),
      latched_(agents, 0) {}

bool FaultInjector::dropShare(std::size_t receiver) {
  if (config_.drop_rate <= 0.0) return false;  // no draw: runs without faults stay identical
  ++stats_[receiver].shares_offered;
  if (rng_.uniform() >= config_.drop_rate) return false;
  ++stats_[receiver].shares_dropped;
  return true;
}

const std::vector<planner::Obstacle>& FaultInjector::deliverObstacles(std::size_t agent,
                                                                     std::vector<planner::Obstacle> fresh) {
  if (config_.drop_rate > 0.0 && rng_.uniform() < config_.drop_rate) {
    ++stats_[agent].obstacle_updates_dropped;
  } else {
    last_obstacles_[agent] = std::move(fresh);
  }
  return last_obstacles_[agent];
}

bool FaultInjector::plannerAnswers(std::size_t agent, double t) {
  for (const PlannerKill& k : config_.kills) {
    if (static_cast<std::size_t>(k.agent) != agent || t < k.at - 1e-9) continue;
    if (k.restart >= 0.0 && t >= k.restart - 1e-9) continue;
    if (stats_[agent].planner_killed_s < 0.0) stats_[agent].planner_killed_s = t;
    return false;
  }
  return true;
}

void FaultInjector::planPublished(std::size_t agent, double t) {
  last_plan_[agent] = t;
  latched_[agent] = 0;  // a fresh plan releases the e-stop (a restarted planner)
}

bool FaultInjector::estopped(std::size_t agent, double t) {
  if (config_.kills.empty()) return false;  // every agent plans every step
  if (!latched_[agent] && t - last_plan_[agent] > config_.plan_timeout + 1e-9) {
    latched_[agent] = 1;
    if (stats_[agent].estop_s < 0.0) stats_[agent].estop_s = t;
  }
  if (latched_[agent]) ++stats_[agent].estop_steps;
  return latched_[agent] != 0;
}

}  // namespace pecman::sim
