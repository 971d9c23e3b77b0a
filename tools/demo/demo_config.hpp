// pecman-demo options and the configuration files it writes for the
// processes (one source of truth for starts, goals and the transforms T_i,
// written into world.yaml, central.yaml and onboard.yaml).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::demo {

/// One scheduled fault. `at` [s] counts from "fleet running" (every robot
/// has received its first plan).
struct FaultSpec {
  enum class Kind {
    kKillCentral,     ///< SIGKILL pecman-central; measure each robot's e-stop
    kStartCentral,    ///< start pecman-central again (after a kill)
    kRestartCentral,  ///< SIGTERM + start again
    kKillOnboard,     ///< SIGKILL the robot's pecman-onboard and start it again at once
    kStopMotor,       ///< SIGSTOP the robot's pecman-motor-sim
    kContMotor,       ///< SIGCONT it
  };
  Kind kind = Kind::kKillCentral;
  std::string robot;  ///< for the onboard/motor kinds
  double at = 0.0;
  std::string text;   ///< as given, for reports
};
const char* toString(FaultSpec::Kind k);
/// "kill-central@20,kill-onboard:robot1@15,stop-motor:robot2@10".
core::Result<std::vector<FaultSpec>> parseFaults(const std::string& text);

struct DemoOptions {
  int robots = 4;
  std::string scenario = "building";  ///< pecman-sim Table I name (ignored with walls_file)
  std::string walls_file;             ///< or a walls text file (starts/goals chosen automatically)
  std::vector<core::Vec2> starts, goals;  ///< explicit starts/goals in "map" (one per robot), else automatic
  std::uint64_t seed = 1;             ///< scenario, pedestrians, planner seeds
  int pedestrians = 30;
  double time_limit = 240.0;          ///< [s] from "fleet running"
  double start_timeout = 60.0;        ///< [s] until every process is up and every robot has a plan
  std::string out_dir = "out/demo";
  std::string bin_dir;                ///< where the pecman-* executables are (default: next to pecman-demo)
  std::string repo_dir;               ///< for config/dds/cyclonedds-loopback.xml
  std::optional<std::uint32_t> domain;  ///< default: a free one (flock), 20..101
  bool headless = false;              ///< no PNG/MP4
  bool auto_reset = true;             ///< operator: reset latched e-stops once their sources are clear
  double auto_reset_delay = 1.0;      ///< [s] latched this long before the first reset request
  double map_resolution = 0.05;       ///< [m/cell] world SLAM grids
  /// Experiments only: replace the shipped planning.planner.clearance /
  /// switch the onboard obstacle/scan-in-zone stops; unset: the shipped
  /// config/*.yaml values (what the demo, the soak and the docs use).
  std::optional<double> clearance;
  std::optional<bool> zone_estops;
  double dds_drop = 0.0;              ///< PECMAN_DDS_DROP for the children
  std::string drop_topics;            ///< PECMAN_DDS_DROP_TOPICS
  std::vector<FaultSpec> faults;
  double fault_hold = 3.0;            ///< [s] kill-central: how long "stays stopped" is checked
  double grace = 5.0;                 ///< [s] SIGTERM -> SIGKILL at shutdown
  double video_fps = 12.0;
  double frame_period = 0.25;         ///< [s] of simulated time per animation frame
  bool verbose = false;
  bool patrol = false;                ///< soak: shuttle start <-> goal until the time limit
  bool render_only = false;           ///< only draw OUT from an earlier run's files
};

/// Parses argv (after the program name). Throws tools::CliError on a bad
/// command line; `--help` prints usage and exits 0.
DemoOptions parseOptions(int argc, char** argv);

struct DemoRobot {
  std::string name;       ///< robot1..robotN
  core::Pose2 start;      ///< in "map"
  core::Vec2 goal{0, 0};  ///< in "map"
  core::Pose2 transform;  ///< T_i: "<name>/map" in "map" (= start: SLAM starts where the robot does)
};

struct DemoWorld {
  std::string name;
  core::WallMap walls{core::Box{}};
  std::vector<DemoRobot> robots;
  int iterations = 5000;  ///< planner iterations (Table I for a scenario)
  double step = 1.0;
  double goal_tolerance = 0.5;
};

/// Paths and ids of one run.
struct RunLayout {
  std::string out;       ///< absolute output directory
  std::string config;    ///< out/config
  std::string logs;      ///< out/logs
  std::string world;     ///< out/world (pecman-world --record)
  std::string record;    ///< out/record (the launcher's DDS recorder)
  std::string state;     ///< out/state (pecman-central --state: the goals a restart resumes)
  std::string bus_root;  ///< /tmp/pecman-demo.<pid>: unix CAN buses (short paths for sockets)
  std::string dds_uri;   ///< file:// URI of the loopback config
  std::uint32_t domain = 0;
};

/// Resolves starts and goals through pecman-world's own config loader and
/// world builder (so the launcher and the world agree by construction).
core::Result<DemoWorld> resolveWorld(const DemoOptions& o);
/// The same from a world.yaml text (e.g. OUT/config/world.yaml of an earlier run).
core::Result<DemoWorld> worldFromText(const DemoOptions& o, const std::string& text, const std::string& source);

std::string worldYaml(const DemoOptions& o, const DemoWorld& w, const RunLayout& l);
/// The shipped config/central.yaml and config/onboard.yaml with only the
/// run's own keys replaced (domain, DDS file, CAN bus, bounds, seeds, robots,
/// the scenario's planner step/iterations; --clearance / --zone-estops only
/// when given). Errors: the shipped file is missing or malformed.
core::Result<std::string> centralYaml(const DemoOptions& o, const DemoWorld& w, const RunLayout& l);
core::Result<std::string> onboardYaml(const DemoOptions& o, const RunLayout& l);
/// Writes the three files into l.config.
core::Result<void> writeConfigs(const DemoOptions& o, const DemoWorld& w, const RunLayout& l);

/// Takes a DDS domain id no other pecman process holds (the same lock files
/// as pecman::dds_testing: /tmp/pecman-dds-domains/<id>.lock), kept until exit.
core::Result<std::uint32_t> claimDomain(std::optional<std::uint32_t> wanted);

}  // namespace pecman::demo
