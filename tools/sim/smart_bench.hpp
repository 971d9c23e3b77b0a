// The single-robot SMART benchmark (SMART paper, Shen et al. 2023; see
// docs/REPRODUCTION.md): a 32 x 32 m room, start (2, 2), goal (30, 30),
// 15 discs of radius 1 m moving between random waypoints at a fixed speed,
// a point robot at 4 m/s. Used as a regression scenario for dynamic morphing.
#pragma once

#include <cstdint>
#include <vector>

#include "shared/core/clock.hpp"
#include "shared/core/result.hpp"

namespace pecman::sim {

struct SmartBenchConfig {
  double obstacle_speed = 1.0;   ///< [m/s]
  int trials = 10;
  std::uint64_t seed = 1;        ///< trial i uses seed + i
  int obstacles = 15;
  double obstacle_radius = 1.0;  ///< [m]
  double robot_speed = 4.0;      ///< [m/s]
  double dt = 0.1;               ///< control step [s] (the SMART code's)
  double time_limit = 120.0;     ///< [s]
  int iterations = 3000;         ///< RRT* samples for the tree
  double step = 1.0;             ///< RRT* step [m]
  double clearance = 0.0;        ///< robot radius for walls (point robot, as SMART)

  /// A trial runs time_limit / dt control steps: at most this many.
  static constexpr double kMaxSteps = 1e6;
  /// Errors start with the field's name (obstacle_speed, robot_speed, step,
  /// dt, time_limit, trials, obstacles, obstacle_radius).
  core::Result<void> validate() const;
};

struct SmartTrial {
  std::uint64_t seed = 0;
  bool success = false;
  bool collision = false;
  bool timeout = false;
  double time_s = 0.0;
  double path_length = 0.0;
  int replans = 0;
  int stopped_steps = 0;
};

struct SmartBenchResult {
  std::vector<SmartTrial> trials;
  std::vector<double> replan_us;  ///< time of every morph that replanned
  double success_rate = 0.0;
  int collisions = 0;
  int timeouts = 0;
  double replan_ms_mean = 0.0;
  double replan_ms_median = 0.0;
  double replan_ms_p99 = 0.0;
};

/// Runs the benchmark. `clock` times the planner (nullptr: timings are 0).
SmartBenchResult runSmartBench(const SmartBenchConfig& cfg, const core::Clock* clock);

/// Percentile q in [0, 1] of `v` (linear interpolation); 0 for an empty vector.
double percentile(std::vector<double> v, double q);

}  // namespace pecman::sim
