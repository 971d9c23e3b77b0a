// The central server's configuration (config/central.yaml): robots, frames,
// transforms, goals, mode, strategy, rates, DDS domain, planner and
// coordination parameters, the thread table. One YAML file -> FleetConfig,
// validated; every error names the key ("robots[1].transform.yaw: expected
// a finite number, got 'north'"). docs/CENTRAL.md lists every key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "central/coord/params.hpp"
#include "central/mapping/wall_ingest.hpp"
#include "central/planner/params.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/msg/dds/security_config.hpp"  // header-only SecurityFiles

namespace pecman::fleet {

/// Shared perception (every planner gets every robot's new walls) or
/// independent operation (a planner gets only its own robot's), PECMAN Phase 2.
enum class MapMode : std::uint8_t { kShared, kIndependent };
const char* toString(MapMode m);

struct RobotConfig {
  std::string name;                  ///< "robot1": topics /robot1/...; frame "robot1/map"
  /// T_i: pose of the robot's SLAM frame "<name>/map" in the planning frame.
  core::Pose2 transform;
  std::optional<core::Vec2> goal;    ///< in the planning frame; none: wait for goal_pose
  double criticality = 0.0;          ///< King priority input (coord weights)
};

struct RatesConfig {
  double control_hz = 20.0;          ///< planning and coordination rate (paper: dt 0.05 s)
  double heartbeat_hz = 20.0;        ///< /central/heartbeat
  double markers_hz = 2.0;           ///< /fleet/markers; 0 = off
  double plan_republish_s = 0.5;     ///< an unchanged plan is re-sent at least this often
};

struct TimeoutsConfig {
  double pose_lost_s = 1.0;          ///< no pose for this long: the robot is lost
  /// A lost robot stays a (still) obstacle at its last pose this long, then
  /// it is dropped, so a dead robot does not block the others forever.
  double lost_obstacle_s = 10.0;
  /// A robot with a goal that comes neither 0.5 m nearer nor moves 2 m for
  /// this long is stuck: logged and counted (core::ProgressWatch).
  double stuck_s = 30.0;
};

struct IngestConfig {
  mapping::ExtractParams extract;    ///< transform is set per robot; defaults: walls = occupied cells
  std::uint64_t max_grid_cells = std::uint64_t{64} << 20;  ///< bigger OccupancyGrids are rejected
  std::uint64_t max_deltas = std::uint64_t{1} << 14;       ///< DeltaLog capacity (live entries; laggards evicted)
};

/// The thread table's sizes (the threads themselves are listed once, in
/// server_threads.hpp).
struct ThreadsConfig {
  /// 0: one planner thread per robot; N > 0: a pool of N workers, robot i
  /// pinned to worker i % N.
  int planner_workers = 0;
  int max_threads = 40;              ///< bound on the table's total
};

struct FleetConfig {
  std::string source;                ///< file name, for messages
  std::vector<RobotConfig> robots;
  std::string planning_frame = "map";
  core::Box bounds{core::Vec2(-50.0, -50.0), core::Vec2(50.0, 50.0)};  ///< planning area
  double wall_cell = 1.0;  ///< WallMap grid cell [m], in [0.01, 1000]
  /// Bound on the server's grid memory (wall indexes and node grids, all
  /// robots; gridBytes()) [MiB]: bounds and cells that need more are refused.
  double max_grid_mb = 1024.0;
  MapMode mode = MapMode::kShared;
  planner::Params planner;           ///< paper defaults; planner.strategy from `strategy`
  std::uint64_t seed = 1;            ///< planner RNG seeds (robot i: split(i))
  double goal_tolerance = 0.5;       ///< at the goal within this [m]
  double robot_radius = 0.5;         ///< obstacle radius of other robots [m]
  double robot_max_speed = 1.0;      ///< [m/s]
  RatesConfig rates;
  TimeoutsConfig timeouts;
  IngestConfig ingest;
  bool coord_enabled = true;
  coord::Params coord;
  ThreadsConfig threads;
  std::optional<std::uint32_t> dds_domain;  ///< none: ROS_DOMAIN_ID, else 0
  std::string dds_config;            ///< Cyclone XML / URI; "" = CYCLONEDDS_URI
  std::optional<dds::SecurityFiles> dds_security;  ///< dds.security (DDS Security); none = off
  std::string log_level = "info";
  /// Goal state file (pecman-central --state; not a config key): accepted
  /// goals are written there and a restart resumes them (goal_state.hpp).
  std::string state_file;

  /// Index of the robot called `name`, -1 if none.
  int robotIndex(std::string_view name) const;
  /// "<robot>/map".
  std::string robotFrame(int robot) const { return robots[static_cast<std::size_t>(robot)].name + "/map"; }
};

/// Parses YAML text (`source` names it in errors) and validates everything.
core::Result<FleetConfig> parseConfig(std::string_view yaml, std::string_view source);
/// Reads and parses a file.
core::Result<FleetConfig> loadConfig(const std::string& path);
/// The cross-field checks parseConfig runs (usable on a config built in code).
core::Result<void> validate(const FleetConfig& c);
/// Peak memory of the grids this config makes the server allocate [bytes]:
/// the ingest and coordination wall indexes, per robot the planner's wall
/// index, the walls-before-the-goal index and the copy a re-plan makes
/// (core::wallMapGridCells each), and the planner's node grid
/// (planner::treeGridCells).
double gridBytes(const FleetConfig& c);

}  // namespace pecman::fleet
