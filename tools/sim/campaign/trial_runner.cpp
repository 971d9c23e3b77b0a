#include "tools/sim/campaign/trial_runner.hpp"

#include <ctime>

namespace pecman::sim::campaign {
namespace {

// CPU time of this (single-threaded worker) process [ms]. On a loaded
// machine it is the honest cost of a trial; wall time also counts waiting.
double processCpuMs() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

}  // namespace

TrialRow runCampaignTrial(const TrialKey& key, const tools::WorldOptions& base, bool timing) {
  const double cpu0 = timing ? processCpuMs() : 0.0;
  tools::WorldOptions w = base;
  w.scenario = key.scenario;
  w.map_yaml.clear();
  w.walls_file.clear();
  w.seed = key.seed;
  w.config.seed = key.seed;
  const auto strategy = planner::parseStrategy(key.strategy);
  if (!strategy) throw std::runtime_error(strategy.error().message);
  w.config.strategy = *strategy;
  w.config.shared = key.mode == "shared";
  Scenario scenario = tools::buildScenario(w);
  Simulation sim(std::move(scenario), w.config, timing ? &core::steadyClock() : nullptr);
  const auto layer = tools::makeCorridorLayer(w);
  sim.setCorridorLayer(layer.get());
  const TrialResult r = sim.run();
  TrialRow row;
  row.key = key;
  row.agents = static_cast<int>(r.agents.size());
  row.success = r.success;
  row.team_time_s = r.team_time_s;
  for (const AgentResult& a : r.agents) {
    row.agent_time_s.push_back(a.time_s);
    row.walls_discovered += a.walls_discovered;
    row.walls_received += a.walls_received;
  }
  row.rebuilds = r.rebuilds;
  row.replans = r.replans;
  row.replan_ms = timing ? r.replan_ms_total : 0.0;
  row.collisions = r.collisions;
  row.ped_collisions = r.ped_collisions;
  row.robot_collisions = r.robot_collisions;
  row.steps = r.steps;
  row.wall_ms = timing ? r.wall_ms : 0.0;
  row.cpu_ms = timing ? processCpuMs() - cpu0 : 0.0;
  return row;
}

}  // namespace pecman::sim::campaign
