#include "tools/sim/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "tools/sim/planner_cache.hpp"
#include "tools/sim/simulation_agent.hpp"

namespace pecman::sim {

using core::Vec2;

Simulation::Simulation(Scenario scenario, const SimConfig& config, const core::Clock* clock,
                       PlannerCache* cache)
    : scenario_(std::move(scenario)), config_(config), clock_(clock), world_rng_(config.seed) {
  core::Stopwatch sw(clock_);
  planner::Params p = config_.planner;
  p.iterations = scenario_.iterations;
  p.step = scenario_.step;
  p.clearance = config_.plannerClearance();
  p.strategy = config_.strategy;
  const core::Box bounds = scenario_.walls.bounds();
  const std::size_t n = std::min(scenario_.starts.size(), scenario_.goals.size());
  core::Rng seeds(config_.seed ^ 0x5EEDULL);
  for (std::size_t i = 0; i < n; ++i) {
    auto a = std::make_unique<Agent>(static_cast<int>(i), scenario_.starts[i], scenario_.goals[i],
                                     scenario_.walls.walls(), config_.wall_cell, seeds.next());
    // The building is unknown: every agent starts with an empty map.
    a->planner = cache ? cache->make(p, bounds, a->goal, a->rng, clock_)
                       : std::make_unique<planner::Planner>(p, core::WallMap(bounds), a->goal, a->rng, clock_);
    agents_.push_back(std::move(a));
  }
  faults_ = std::make_unique<FaultInjector>(config_.faults, agents_.size(), config_.seed);
  // Pedestrians: free points, away from the agents' starts and goals.
  for (int k = 0; k < config_.pedestrians; ++k) {
    Pedestrian ped;
    for (int attempt = 0; attempt < 1000; ++attempt) {
      ped.pos = Vec2(world_rng_.uniform(bounds.min.x(), bounds.max.x()),
                     world_rng_.uniform(bounds.min.y(), bounds.max.y()));
      bool ok = scenario_.walls.pointClear(ped.pos, config_.ped_radius + 0.1) &&
                (!scenario_.walkable || scenario_.walkable(ped.pos));
      for (const auto& a : agents_) {
        ok = ok && core::dist(ped.pos, a->pos) > 3.0 && core::dist(ped.pos, a->goal) > 2.0;
      }
      if (ok) break;
    }
    ped.waypoint = ped.pos;
    nextPedestrianLeg(ped, scenario_.walls, config_, world_rng_, scenario_.walkable);
    peds_.push_back(ped);
  }
  wall_ms_ += sw.elapsedMicros() / 1000.0;
}

Simulation::~Simulation() = default;

std::size_t Simulation::agentCount() const { return agents_.size(); }
Vec2 Simulation::agentPos(std::size_t i) const { return agents_[i]->pos; }
const planner::Planner& Simulation::planner(std::size_t i) const { return *agents_[i]->planner; }
const std::vector<Vec2>& Simulation::lidarHits(std::size_t i) const { return agents_[i]->hits; }
const core::CoordCommand& Simulation::command(std::size_t i) const { return agents_[i]->cmd; }

bool Simulation::allDone() const {
  return std::all_of(agents_.begin(), agents_.end(), [](const auto& a) { return a->done; });
}

bool Simulation::step() {
  if (finished_) return false;
  core::Stopwatch sw(clock_);
  scanAndShare();
  repair();
  coordinate();
  move();
  movePedestrians();
  time_ += config_.dt;
  ++steps_;
  if (allDone() || time_ >= config_.time_limit - 1e-9) finished_ = true;
  wall_ms_ += sw.elapsedMicros() / 1000.0;
  return !finished_;
}

TrialResult Simulation::run() {
  while (step()) {
  }
  return result();
}

TrialResult runTrial(Scenario scenario, const SimConfig& config, const core::Clock* clock,
                     CorridorLayer* layer) {
  Simulation sim(std::move(scenario), config, clock);
  sim.setCorridorLayer(layer);
  return sim.run();
}

}  // namespace pecman::sim
