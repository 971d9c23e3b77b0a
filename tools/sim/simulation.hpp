// Simulation: the PECMAN multi-agent loop (Δt = 0.05 s).
//
// Per step: (1) LiDAR: every agent casts rays; walls, pedestrians and other
// robots occlude; the wall portions actually hit and not yet known enter the
// agent's map (in cells of `wall_cell` along each wall, as a SLAM grid would
// mark them). (2) Shared perception: new portions are broadcast to every
// agent (shared mode) or stay with their finder (independent mode).
// (3) Repair: each agent's planner repairs for new walls (strategy) and
// morphs for dynamic obstacles (pedestrians and the other robots it sees).
// (4) Corridor coordination (an optional CorridorLayer: King/flee/push).
// Then agents move (holonomic pure pursuit at their speed) and pedestrians
// walk; every motion is checked against the true map: a robot never moves
// through a wall — the step is refused and counted as a collision.
//
// Deterministic: the same scenario, config and seed give bit-identical
// results (timings aside, which are measured with the injected clock).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "central/planner/planner.hpp"
#include "shared/core/clock.hpp"
#include "tools/sim/corridor_layer.hpp"
#include "tools/sim/faults.hpp"
#include "tools/sim/scenario.hpp"

namespace pecman::sim {

class PlannerCache;

struct SimConfig {
  planner::Strategy strategy = planner::Strategy::kLazyEager;
  bool shared = true;            ///< shared perception (false: independent)
  int pedestrians = 30;
  double dt = 0.05;              ///< [s]
  double time_limit = 600.0;     ///< [s] per trial
  double robot_radius = 0.5;     ///< [m]
  double robot_speed = 2.5;      ///< [m/s]
  double sensor_range = 10.0;    ///< LiDAR range r_s [m]
  int lidar_rays = 180;          ///< over 360 degrees
  double ped_radius = 0.3;       ///< [m]
  double ped_speed_min = 0.5;    ///< [m/s]
  double ped_speed_max = 2.0;    ///< [m/s]
  double goal_tolerance = 0.5;   ///< [m]
  double lookahead = 1.0;        ///< pure-pursuit carrot distance [m]
  double wall_cell = 0.25;       ///< walls are discovered in cells this long (as a SLAM grid) [m]
  double planning_margin = 0.05; ///< planner clearance = robot_radius + this [m]
  /// The clearance the planner keeps from walls (also what `run` and `plan`
  /// check reachability with) [m].
  double plannerClearance() const { return robot_radius + planning_margin; }
  std::uint64_t seed = 1;        ///< pedestrians and planner sampling
  planner::Params planner;       ///< base planner parameters (iterations/step from the scenario)
  FaultConfig faults;            ///< fault injection (faults.hpp); off by default
};

struct AgentResult {
  bool reached = false;
  double time_s = 0.0;           ///< time to reach the goal (time limit if not reached)
  double distance_m = 0.0;
  int rebuilds = 0;              ///< full rebuilds (the paper's "rebuilds")
  int replans = 0;               ///< dynamic morphs
  int static_repairs = 0;
  int static_skipped = 0;
  double replan_ms = 0.0;        ///< planner time in calls that changed the tree
  int wall_collisions = 0;       ///< motion steps refused by a true wall
  int ped_collisions = 0;        ///< steps in contact with a pedestrian (contact time / dt)
  int robot_collisions = 0;      ///< steps in contact with another robot (contact time / dt)
  int ped_contacts = 0;          ///< contacts with a pedestrian: onsets (one per touch, however long)
  int robot_contacts = 0;        ///< contacts with another robot: onsets
  int walls_discovered = 0;      ///< wall portions found by its own LiDAR
  int walls_received = 0;        ///< wall portions received from teammates
  int stopped_steps = 0;         ///< steps without a valid path
  int stuck_episodes = 0;        ///< times it made no progress for 30 s (core::ProgressWatch)
  double stuck_s = 0.0;          ///< time in those episodes, from each one's last progress [s]
  AgentFaultStats faults;        ///< what fault injection did to this agent
};

struct TrialResult {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string strategy;
  std::string mode;              ///< "shared" or "independent"
  bool success = false;          ///< every agent reached its goal in time
  double team_time_s = 0.0;      ///< max_i T_i
  std::vector<AgentResult> agents;
  int rebuilds = 0;
  int replans = 0;
  double replan_ms_total = 0.0;
  int collisions = 0;            ///< wall collisions (all agents)
  int ped_collisions = 0;        ///< contact steps summed over the agents
  int robot_collisions = 0;      ///< contact steps summed over the agents (both of a pair)
  int ped_contacts = 0;          ///< onsets, summed over the agents
  int robot_contacts = 0;        ///< onsets, one per pair and touch
  int stuck_agents = 0;          ///< agents with at least one stuck episode
  int steps = 0;
  double wall_ms = 0.0;          ///< wall-clock time of the trial
  bool faults = false;           ///< fault injection was on (summary.json gets the counters)
};

/// What the simulator exposes for rendering and tests.
struct Pedestrian {
  core::Vec2 pos{0.0, 0.0};
  core::Vec2 vel{0.0, 0.0};
  core::Vec2 waypoint{0.0, 0.0};
  double speed = 1.0;
};

class Simulation {
 public:
  /// `cache` (optional, outlives nothing: it is used here only) supplies the
  /// agents' initial planners; results are the same with or without it.
  Simulation(Scenario scenario, const SimConfig& config, const core::Clock* clock = nullptr,
             PlannerCache* cache = nullptr);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Optional Phase 4 layer (not owned; nullptr = none).
  void setCorridorLayer(CorridorLayer* layer) { layer_ = layer; }

  /// Advances one step. Returns false when the trial is over.
  bool step();
  /// Runs to the end and returns the result.
  TrialResult run();
  TrialResult result() const;

  // ---- state for rendering and tests ----
  double time() const { return time_; }
  bool finished() const { return finished_; }
  const Scenario& scenario() const { return scenario_; }
  const SimConfig& config() const { return config_; }
  std::size_t agentCount() const;
  core::Vec2 agentPos(std::size_t i) const;
  const planner::Planner& planner(std::size_t i) const;
  const std::vector<core::Vec2>& lidarHits(std::size_t i) const;  ///< last scan's hit points
  const core::CoordCommand& command(std::size_t i) const;
  const std::vector<Pedestrian>& pedestrians() const { return peds_; }

 private:
  struct Agent;
  void scanAndShare();
  void repair();
  void coordinate();
  void move();
  void movePedestrians();
  bool allDone() const;

  Scenario scenario_;
  SimConfig config_;
  const core::Clock* clock_;
  CorridorLayer* layer_ = nullptr;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<Pedestrian> peds_;
  std::vector<char> robot_touch_;  ///< [i * n + j], i < j: in contact at the last step
  std::vector<char> ped_touch_;    ///< [i * peds + k]
  core::Rng world_rng_;
  std::vector<core::Vec2> ray_dirs_;  // LiDAR ray directions (scanAndShare)
  double time_ = 0.0;
  int steps_ = 0;
  bool finished_ = false;
  double wall_ms_ = 0.0;
  std::unique_ptr<FaultInjector> faults_;
};

/// Convenience: build, run, return.
TrialResult runTrial(Scenario scenario, const SimConfig& config, const core::Clock* clock,
                     CorridorLayer* layer = nullptr);

}  // namespace pecman::sim
