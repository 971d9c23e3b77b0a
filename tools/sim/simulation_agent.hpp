// Internal: the simulator's per-agent state (shared by simulation*.cpp).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "shared/core/progress_watch.hpp"
#include "tools/sim/known_walls.hpp"
#include "tools/sim/simulation.hpp"

namespace pecman::sim {

using core::Vec2;

struct Simulation::Agent {
  Agent(int i, Vec2 start, Vec2 g, const std::vector<core::Segment>& true_walls, double cell,
        std::uint64_t seed)
      : id(i), pos(start), goal(g), rng(seed), known(true_walls, cell) {}
  int id;
  Vec2 pos;
  Vec2 vel{0.0, 0.0};
  Vec2 goal;
  core::Rng rng;                                 // planner sampling (outlives the planner)
  std::unique_ptr<planner::Planner> planner;
  KnownWalls known;                              // per true wall: known cells along it
  std::vector<core::Segment> new_walls;          // this step's new portions (own + shared)
  std::vector<std::pair<std::size_t, std::pair<std::uint32_t, std::uint32_t>>> found;  // own cell runs, to share
  std::vector<Vec2> hits;                        // last scan's hit points
  std::vector<planner::Obstacle> seen_peds;      // pedestrians hit by the last scan
  std::vector<planner::Obstacle> seen_robots;    // other robots hit by the last scan
  std::vector<Vec2> path;                        // current path points
  core::CoordCommand cmd;
  AgentResult res;
  core::ProgressWatch progress;                  // stuck episodes (res.stuck_*)
  bool done = false;
};

/// Random-waypoint walking: the next leg heads in a random direction for
/// 1..10 m through free space at a speed drawn from the config's range, to a
/// point that is `walkable` if given (Scenario::walkable); if no free leg is
/// found the pedestrian stands still this time.
void nextPedestrianLeg(Pedestrian& p, const core::WallMap& walls, const SimConfig& cfg,
                       core::Rng& rng, const SolidFn& walkable = {});

}  // namespace pecman::sim
