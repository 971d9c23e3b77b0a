#include "tools/sim/corridor/corridor_trial.hpp"


#include "tools/sim/corridor/corridor_monitor.hpp"
#include "tools/sim/corridor/king_layer.hpp"
#include "tools/sim/corridor/orca_layer.hpp"

namespace pecman::sim::corridor {

const char* toString(Policy p) {
  switch (p) {
    case Policy::kKing: return "king";
    case Policy::kOrca: return "orca";
    case Policy::kNone: return "none";
  }
  return "?";
}

core::Result<Policy> parsePolicy(const std::string& name) {
  if (name == "king") return Policy::kKing;
  if (name == "orca") return Policy::kOrca;
  if (name == "none") return Policy::kNone;
  return core::makeError("unknown policy '" + name + "': expected king, orca or none");
}



CorridorTrial runCorridorTrial(const TrialConfig& cfg, const core::Clock* clock) {
  CorridorTrial out;
  out.seed = cfg.seed;
  auto scenario = makeCorridorScenario(cfg.spec, cfg.agents, cfg.seed, cfg.sim.robot_radius);
  if (!scenario) {
    out.error = scenario.error().message;
    return out;
  }
  out.scenario = *scenario;
  std::unique_ptr<KingLayer> king;
  std::unique_ptr<OrcaLayer> orca;
  CorridorLayer* inner = nullptr;
  if (cfg.policy == Policy::kKing) {
    coord::Params kp = cfg.king;
    kp.seed = cfg.seed;
    auto k = KingLayer::create(kp);
    if (!k) {
      out.error = k.error().message;
      return out;
    }
    king = std::move(k.value());
    inner = king.get();
  } else if (cfg.policy == Policy::kOrca) {
    if (auto ok = cfg.orca.validate(); !ok) {
      out.error = ok.error().message;
      return out;
    }
    orca = std::make_unique<OrcaLayer>(cfg.orca, cfg.sim.lookahead);
    inner = orca.get();
  }
  SimConfig sc = cfg.sim;
  sc.seed = cfg.seed;
  TrialMonitor monitor(inner, king.get(), cfg.deadlock_s, cfg.progress_eps, cfg.record, out);
  Simulation sim(std::move(scenario.value()), sc, clock);
  sim.setCorridorLayer(&monitor);
  while (sim.step()) {
    if (monitor.deadlocked()) break;
  }
  const TrialResult r = sim.result();
  out.deadlock = monitor.deadlocked();
  out.success = r.success && !out.deadlock && out.error.empty();
  out.timeout = !r.success && !out.deadlock;
  out.time_s = out.success ? r.team_time_s : sim.time();
  for (const AgentResult& a : r.agents) out.reached += a.reached ? 1 : 0;
  out.wall_collisions = r.collisions;
  out.collisions = out.robot_contacts + out.wall_collisions;
  out.steps = r.steps;
  out.wall_ms = r.wall_ms;
  return out;
}

}  // namespace pecman::sim::corridor
