// OnboardConfig: everything pecman-onboard reads from its YAML file
// (config/onboard.yaml documents every key), validated once at start-up.
//
// "{robot}" in frames, the topic namespace and can.bus is replaced by the
// robot name, so one file serves many robots: `--robot robot2` with
// `bus: unix:/tmp/pecman-demo/{robot}-can` gives robot2 its own bus.
// Errors are Results whose message names the file, line and key, e.g.
//   onboard.yaml:14: follower.lookahead_time: expected a number in [0.01, 10] s, got 'fast'
// Unknown keys are errors too (a typo never silently keeps a default).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "onboard/app/grid_walls.hpp"
#include "onboard/core/control_core.hpp"
#include "shared/core/result.hpp"
#include "shared/msg/dds/security_config.hpp"
#include "shared/perception/residual_tracker.hpp"

namespace pecman::onboard::app {

enum class Realtime : std::uint8_t { kOff, kAuto, kOn };
enum class LogLevel : std::uint8_t { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };
core::Result<LogLevel> parseLogLevel(std::string_view s);
const char* toString(LogLevel l);

struct OnboardConfig {
  std::string source;  ///< file the config came from ("<text>" for strings)

  // robot:
  std::string robot = "robot1";
  double robot_radius = 0.5;  ///< [m]
  double max_speed = 1.0;     ///< [m/s]

  // frames: (resolved, "{robot}" replaced)
  std::string map_frame;   ///< SLAM frame of plan, pose, map, obstacles ("robot1/map")
  std::string scan_frame;  ///< frame of /<robot>/scan ("robot1/base_link")

  // topics:
  std::string ns;                       ///< "/robot1": robot topics are <ns>/plan, ...
  std::string central_heartbeat_topic;  ///< "/central/heartbeat"

  // dds:
  std::optional<std::uint32_t> domain_id;  ///< unset: ROS_DOMAIN_ID, else 0
  std::string dds_config;                  ///< Cyclone XML or URI; "" = CYCLONEDDS_URI
  std::optional<dds::SecurityFiles> dds_security;  ///< dds.security (DDS Security); none = off
  double publish_period = 0.05;            ///< [s] DDS thread wake-up bound (state publishing)
  double heartbeat_period = 0.1;           ///< [s] /<robot>/heartbeat
  bool central_degraded_ok = true;         ///< a DEGRADED central heartbeat still counts

  // control:, follower:, supervisor:, limiter:, stop_zone:, can: (motor)
  ControlParams control;
  double reset_clear_time = 0.25;  ///< [s] all sources clear this long before a reset acts
  double reset_window = 2.0;       ///< [s] a reset request stays pending this long

  // perception:
  perception::TrackerParams tracker;
  GridWallParams grid;
  bool require_map = true;              ///< no /obstacles until a map arrived
  std::uint32_t max_scan_ranges = 4096;

  // can:
  std::string can_bus;  ///< resolved spec: socketcan:IFACE or unix:DIR
  std::uint32_t can_bitrate = 500000;
  std::uint32_t can_restart_ms = 100;

  // threads:
  Realtime realtime = Realtime::kAuto;
  int control_priority = 70;  ///< SCHED_FIFO priority (realtime != off)
  int can_rx_priority = 75;
  bool lock_memory = false;   ///< mlockall(MCL_CURRENT | MCL_FUTURE)

  /// "<ns>/<name>", e.g. topic("plan") = "/robot1/plan".
  std::string topic(std::string_view name) const;
};

struct ConfigOverrides {
  std::optional<std::string> robot;  ///< --robot NAME
};

/// Parses YAML text; `source` names it in errors.
core::Result<OnboardConfig> parseConfig(std::string_view yaml, std::string_view source,
                                        const ConfigOverrides& overrides = {});
/// Reads and parses a file.
core::Result<OnboardConfig> loadConfig(const std::string& path, const ConfigOverrides& overrides = {});

/// Multi-line human-readable summary (start-up log, --check-config).
std::string describe(const OnboardConfig& c);

/// Replaces every "{robot}" in `s`.
std::string expandRobot(std::string_view s, std::string_view robot);

}  // namespace pecman::onboard::app
