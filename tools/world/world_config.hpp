// The world simulator's configuration (config/world.yaml) -> WorldConfig.
//
// One YAML file, validated; every error names the file, the line and the key
// path, e.g. "world.yaml:14: robots[1].start.yaw: expected a number, got
// 'north'". Unknown keys are errors (typos never pass silently). docs/WORLD.md
// lists every key; defaults are the values below.
//
// Frames: the world's own frame is the shared planning frame "map" (the true
// walls, start poses and goals are in it). robots[i].transform is T_i, the
// pose of the robot's SLAM frame "<robot>/map" in "map" (the same key and
// meaning as config/central.yaml); everything the world publishes for robot i
// is in "<robot>/map" (pose, grid) or "<robot>/base_link" (scan).
// Units: metres, radians, seconds, Hz.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shared/can/decode_any.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/msg/dds/security_config.hpp"

namespace pecman::world {

/// Where the true walls come from: exactly one of scenario, walls_file, map_yaml.
struct WorldSource {
  std::string scenario;          ///< Table I generator name ("building", ...), with `seed`
  std::uint64_t seed = 1;        ///< scenario generator seed
  std::string walls_file;        ///< walls text file (shared/core/walls_io.hpp)
  std::string map_yaml;          ///< ROS map_server YAML (converted by pecman::mapping)
  bool unknown_is_wall = false;  ///< map_yaml: unknown cells are walls
  double goal_tolerance = 0.5;   ///< [m] "reached its goal" in the summary
  /// [m] automatic starts and goals (walls file, map) keep at least this
  /// from every wall; 0 = the largest robot radius. A patrol sends robots
  /// back to their starts, so the central planner's clearance belongs here:
  /// pecman-central refuses goals closer to a wall than that.
  double start_clearance = 0.0;
};

struct TimeParams {
  double dt = 0.01;              ///< physics step [s], run against the wall clock
  double max_catch_up = 0.25;    ///< [s] of missed steps re-run after a stall; more is skipped
  double pose_rate = 50.0;       ///< /<robot>/tracked_pose [Hz]
  double record_period = 0.1;    ///< --record pose rows [s]
};

struct LidarParams {
  int rays = 360;                ///< over 360 degrees, first ray at -pi (base_link)
  double range_min = 0.05;       ///< [m]
  double range_max = 10.0;       ///< [m]
  double rate = 10.0;            ///< scans per second [Hz]
  double noise_sigma = 0.01;     ///< Gaussian range noise [m]; 0 = exact
  std::uint64_t seed = 1;        ///< noise seed (robot i uses a stream split from it)
};

struct GridParams {
  double resolution = 0.05;      ///< [m/cell]
  double rate = 1.0;             ///< /<robot>/map publications per second when changed [Hz]
  double margin = 1.0;           ///< [m] around the world's bounds
};

struct PedestrianParams {
  int count = 30;
  double speed_min = 0.5;        ///< [m/s]
  double speed_max = 2.0;        ///< [m/s]
  double radius = 0.3;           ///< [m]
  std::uint64_t seed = 1;
};

enum class DriveMode : std::uint8_t { kCmdVel, kCan };
const char* toString(DriveMode m);

/// The motor controllers the world listens to on the robot's CAN bus (the
/// same values as the onboard client's MotorLinkParams and pecman-motor-sim).
struct CanParams {
  std::string bus;               ///< "unix:DIR" or "socketcan:IFACE"; "{robot}" -> the name
  can::Profile profile = can::Profile::kNative;
  std::uint8_t node = 1;         ///< native: controller node 1..15
  std::uint8_t left_node = 0;    ///< odrive: left axis node 0..63
  std::uint8_t right_node = 1;   ///< odrive: right axis node 0..63 (!= left)
  double gear_ratio = 1.0;       ///< odrive: motor revolutions per wheel revolution
  int left_sign = 1;             ///< odrive: motor direction for forward wheel motion
  int right_sign = -1;
};

struct RobotParams {
  std::string name;                   ///< "robot1": topics /robot1/..., frames robot1/...
  std::optional<core::Pose2> start;   ///< in "map"; none: the scenario's start
  core::Pose2 transform;              ///< T_i: "<name>/map" in "map"
  std::optional<core::Vec2> goal;     ///< in "map", for the summary only; none: scenario's
  double radius = 0.5;                ///< [m] body disc
  double wheel_radius = 0.1;          ///< [m]
  double track_width = 0.5;           ///< [m] between the wheel contact points
  DriveMode drive = DriveMode::kCmdVel;
  double cmd_vel_timeout = 0.5;       ///< [s] cmd_vel mode: stop without a Twist this long
  CanParams can;
};

struct DdsParams {
  std::optional<std::uint32_t> domain_id;  ///< none: ROS_DOMAIN_ID, else 0
  std::string config;                      ///< Cyclone XML/URI; "" = CYCLONEDDS_URI
  std::optional<dds::SecurityFiles> security;  ///< dds.security (DDS Security); none = off
};

struct WorldConfig {
  std::string source;                  ///< the file name, for messages
  WorldSource world;
  TimeParams time;
  LidarParams lidar;
  GridParams map;
  PedestrianParams pedestrians;
  std::vector<RobotParams> robots;
  DdsParams dds;
};

/// Parses YAML text. `source` names it in errors; relative file paths in it
/// (world.walls, world.map, dds.config) are resolved against `base_dir`.
core::Result<WorldConfig> parseWorldConfig(std::string_view yaml, std::string_view source,
                                           const std::string& base_dir);
/// Reads and parses a file (relative paths resolve against its folder).
core::Result<WorldConfig> loadWorldConfig(const std::string& path);

}  // namespace pecman::world
