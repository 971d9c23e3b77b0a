// Fault injection for sim::Simulation (docs/RELIABILITY.md "Fault injection").
//
// FaultConfig (SimConfig::faults) describes what goes wrong; everything is
// off by default, and with it off the simulation draws no extra random
// numbers, so results are bit-identical to a run without this code.
//
//  - drop_rate P: every shared-perception message (one new wall portion to
//    one teammate) and every dynamic-obstacle update (an agent's seen
//    pedestrians/robots reaching its planner this step) is lost with
//    probability P. A lost wall portion is gone for that teammate (no
//    retransmission; it may still see the wall itself); after a lost
//    obstacle update the planner keeps the last list it got (stale
//    positions). Drawn from a seeded stream of its own: deterministic.
//  - kills: agent i's planner stops answering at `at` [s] (no repair, no new
//    plan); the robot keeps following its last plan (pure pursuit from where
//    it is) until the onboard e-stop fires: plan older than plan_timeout ->
//    zero velocity, latched. restart >= 0: the planner answers again from
//    then on and the first fresh plan releases the e-stop (a reset after the
//    restart).
//
// FaultInjector is the per-trial state; the simulator calls it from its
// phases. Single-threaded like the simulator.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "central/planner/planner.hpp"
#include "shared/core/result.hpp"
#include "shared/core/rng.hpp"

namespace pecman::sim {

struct PlannerKill {
  int agent = 0;         ///< agent index (0-based, the order of the scenario's starts)
  double at = 0.0;       ///< [s] simulation time the planner stops answering
  double restart = -1;   ///< [s] it answers again (< 0: never)
};

struct FaultConfig {
  double drop_rate = 0.0;      ///< [0, 1] per message
  std::vector<PlannerKill> kills;
  double plan_timeout = 0.1;   ///< [s] onboard e-stop on a stale plan (2 missed 20 Hz plans)
  bool any() const { return drop_rate > 0.0 || !kills.empty(); }
  /// Error naming the field: drop_rate outside [0, 1], a negative time, a
  /// restart before its kill, plan_timeout <= 0, an agent index >= agents.
  core::Result<void> validate(std::size_t agents) const;
};

/// Per-agent fault counters (AgentResult::faults).
struct AgentFaultStats {
  int shares_offered = 0;            ///< wall-portion messages sent to it (counted only with drop_rate > 0)
  int shares_dropped = 0;            ///< ... of which lost
  int obstacle_updates_dropped = 0;  ///< steps its planner got a stale obstacle list
  double planner_killed_s = -1.0;    ///< first kill time, -1 if never
  double estop_s = -1.0;             ///< first e-stop (stale plan), -1 if never
  int estop_steps = 0;               ///< steps held at zero velocity by the e-stop
};

class FaultInjector {
 public:
  FaultInjector(const FaultConfig& config, std::size_t agents, std::uint64_t seed);

  bool active() const { return config_.any(); }
  /// Shared perception: true = this message to `receiver` is lost (counted).
  bool dropShare(std::size_t receiver);
  /// The obstacle list the planner of `agent` gets this step: `fresh`, or
  /// the last delivered one when this update is lost (counted).
  const std::vector<planner::Obstacle>& deliverObstacles(std::size_t agent, std::vector<planner::Obstacle> fresh);
  /// False while agent's planner is killed at time t (records the kill).
  bool plannerAnswers(std::size_t agent, double t);
  /// The planner of `agent` produced a plan at t.
  void planPublished(std::size_t agent, double t);
  /// Onboard e-stop at t: the plan is stale; latched until a fresh plan.
  bool estopped(std::size_t agent, double t);

  const AgentFaultStats& stats(std::size_t agent) const { return stats_[agent]; }

 private:
  FaultConfig config_;
  core::Rng rng_;
  std::vector<AgentFaultStats> stats_;
  std::vector<std::vector<planner::Obstacle>> last_obstacles_;
  std::vector<double> last_plan_;
  std::vector<char> latched_;
};

}  // namespace pecman::sim
