// pecman-demo command line (tools/sim/cli_args.hpp) and fault specs.
#include <cstdio>
#include <cstdlib>

#include "central/planner/params.hpp"
#include "tools/demo/demo_config.hpp"
#include "tools/sim/cli_args.hpp"

namespace pecman::demo {
namespace {

constexpr const char* kUsage = R"(usage: pecman-demo [options]
Runs the whole PECMAN system as separate processes over loopback DDS:
pecman-world, pecman-central, and per robot pecman-onboard + pecman-motor-sim,
until every robot reached its goal or the time limit; writes OUT/metrics.json,
OUT/demo.png, OUT/demo.mp4, every process's log (OUT/logs) and the records.

  --robots N            robots (scenario: 2..4, walls file: 1..8; default 4)
  --scenario NAME       pecman-sim Table I floor plan (default building)
  --walls FILE          or a walls text file (starts/goals chosen automatically)
  --starts X,Y:X,Y..    explicit starts in "map", one per robot (with --goals)
  --goals X,Y:X,Y..     explicit goals
  --seed S              scenario, pedestrians, planner and LiDAR seed (1)
  --pedestrians N       (30)
  --time-limit S        seconds after the fleet started moving (240)
  --start-timeout S     until every process is up and every robot has a plan (60)
  --out DIR             output directory (out/demo)
  --headless            no picture or animation
  --domain N            DDS domain id (default: a free one in 20..101)
  --bin-dir DIR         pecman-* executables (default: pecman-demo's folder)
  --repo DIR            source tree, for config/dds/cyclonedds-loopback.xml
  --map-resolution M    world SLAM grid cell [m] (0.05)
  --no-auto-reset       do not reset latched e-stops (the demo's operator)
  --clearance M         experiments: replace the shipped central planner clearance [m]
  --zone-estops on|off  experiments: switch the onboard obstacle/scan-in-zone stops
                        (default: both as in the shipped config/*.yaml)
  --reset-delay S       operator: latched this long before a reset request (1.0)
  --dds-drop P          children drop received DDS samples with probability P
  --drop-topics LIST    ... only on DDS topics containing one of these substrings
  --fault LIST          comma-separated: kill-central@T, start-central@T,
                        restart-central@T, kill-onboard:ROBOT@T (SIGKILL, then
                        started again), stop-motor:ROBOT@T (SIGSTOP),
                        cont-motor:ROBOT@T; T in seconds after the fleet started
  --fault-hold S        kill-central / stop-motor: measure and check this long (3)
  --grace S             SIGTERM -> SIGKILL at shutdown (5)
  --video-fps F         animation playback rate (12)
  --frame-period S      simulated seconds per animation frame (0.25)
  --verbose             more progress lines
  --patrol              soak mode: every robot shuttles between its start and goal
                        (new goals on /ROBOT/goal_pose) until the time limit; exit 0
  --render-only         only draw demo.png / demo.mp4 from the files of an earlier run in OUT
A kill-central (stop-motor) fault without a later start/restart-central
(cont-motor) ends the run once measured ("fault test done", metrics.json faults[]).
Exit status: 0 every robot reached its goal (or the fault test / patrol ended)
and every process stopped cleanly; 1 a process failed or did not start (named,
with the tail of its log); 2 bad command line; 3 time limit before every robot
reached its goal; 130 interrupted (SIGINT/SIGTERM: every process is stopped).
)";

}  // namespace

const char* toString(FaultSpec::Kind k) {
  switch (k) {
    case FaultSpec::Kind::kKillCentral: return "kill-central";
    case FaultSpec::Kind::kStartCentral: return "start-central";
    case FaultSpec::Kind::kRestartCentral: return "restart-central";
    case FaultSpec::Kind::kKillOnboard: return "kill-onboard";
    case FaultSpec::Kind::kStopMotor: return "stop-motor";
    case FaultSpec::Kind::kContMotor: return "cont-motor";
  }
  return "?";
}

core::Result<std::vector<FaultSpec>> parseFaults(const std::string& text) {
  std::vector<FaultSpec> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    pos = comma == std::string::npos ? text.size() : comma + 1;
    const std::size_t at = item.find('@');
    if (at == std::string::npos) return core::makeError("--fault: '" + item + "': expected KIND[:ROBOT]@SECONDS");
    FaultSpec f;
    f.text = item;
    std::string kind = item.substr(0, at);
    const std::size_t colon = kind.find(':');
    if (colon != std::string::npos) {
      f.robot = kind.substr(colon + 1);
      kind = kind.substr(0, colon);
    }
    char* end = nullptr;
    const std::string t = item.substr(at + 1);
    f.at = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !(f.at >= 0.0)) {
      return core::makeError("--fault: '" + item + "': expected a time >= 0 [s] after '@'");
    }
    bool found = false;
    for (auto k : {FaultSpec::Kind::kKillCentral, FaultSpec::Kind::kStartCentral, FaultSpec::Kind::kRestartCentral,
                   FaultSpec::Kind::kKillOnboard, FaultSpec::Kind::kStopMotor, FaultSpec::Kind::kContMotor}) {
      if (kind == toString(k)) {
        f.kind = k;
        found = true;
      }
    }
    if (!found) {
      return core::makeError("--fault: '" + item +
                             "': unknown kind (expected kill-central, start-central, restart-central, "
                             "kill-onboard:ROBOT, stop-motor:ROBOT, cont-motor:ROBOT)");
    }
    const bool per_robot = f.kind == FaultSpec::Kind::kKillOnboard || f.kind == FaultSpec::Kind::kStopMotor ||
                           f.kind == FaultSpec::Kind::kContMotor;
    if (per_robot == f.robot.empty()) {
      return core::makeError("--fault: '" + item + "': " + (per_robot ? "needs :ROBOT" : "takes no robot"));
    }
    out.push_back(f);
  }
  return out;
}

DemoOptions parseOptions(int argc, char** argv) {
  tools::CliArgs a(argc, argv, 1);
  if (a.flag("--help")) {
    std::fputs(kUsage, stdout);
    std::exit(0);
  }
  DemoOptions o;
  o.walls_file = a.text("--walls", "");
  o.scenario = a.text("--scenario", o.scenario);
  const int max_robots = o.walls_file.empty() ? 4 : 8;
  o.robots = static_cast<int>(a.integer("--robots", o.robots, o.walls_file.empty() ? 2 : 1, max_robots));
  const auto points = [&](const char* name) {
    std::vector<core::Vec2> out;
    const std::string t = a.text(name, "");
    std::size_t pos = 0;
    while (pos < t.size()) {
      const std::size_t end = std::min(t.find(':', pos), t.size());
      const std::string item = t.substr(pos, end - pos);
      double x = 0, y = 0;
      char extra = 0;
      if (std::sscanf(item.c_str(), "%lf,%lf%c", &x, &y, &extra) != 2) {
        throw tools::CliError(std::string(name) + ": expected X,Y[:X,Y...], got '" + item + "'");
      }
      out.emplace_back(x, y);
      pos = end + 1;
    }
    return out;
  };
  o.starts = points("--starts");
  o.goals = points("--goals");
  if (o.starts.size() != o.goals.size()) throw tools::CliError("--starts and --goals: expected as many goals as starts");
  if (!o.starts.empty() && static_cast<int>(o.starts.size()) != o.robots) {
    throw tools::CliError("--starts: expected one start per robot (" + std::to_string(o.robots) + ")");
  }
  o.seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, 1'000'000'000));
  o.pedestrians = static_cast<int>(a.integer("--pedestrians", o.pedestrians, 0, 500));
  o.time_limit = a.number("--time-limit", o.time_limit);
  o.start_timeout = a.number("--start-timeout", o.start_timeout);
  o.out_dir = a.text("--out", o.out_dir);
  o.headless = a.flag("--headless");
  if (auto d = a.integer("--domain", 0, 232)) o.domain = static_cast<std::uint32_t>(*d);
  o.bin_dir = a.text("--bin-dir", "");
  o.repo_dir = a.text("--repo", "");
  o.map_resolution = a.number("--map-resolution", o.map_resolution);
  o.auto_reset = !a.flag("--no-auto-reset");
  o.clearance = a.number("--clearance");
  if (auto zone = a.text("--zone-estops")) {
    if (*zone != "on" && *zone != "off") throw tools::CliError("--zone-estops: expected on or off, got '" + *zone + "'");
    o.zone_estops = *zone == "on";
  }
  o.auto_reset_delay = a.number("--reset-delay", o.auto_reset_delay);
  o.dds_drop = a.number("--dds-drop", 0.0);
  o.drop_topics = a.text("--drop-topics", "");
  if (auto f = a.text("--fault")) {
    auto faults = parseFaults(*f);
    if (!faults) throw tools::CliError(faults.error().message);
    o.faults = *faults;
  }
  o.fault_hold = a.number("--fault-hold", o.fault_hold);
  o.grace = a.number("--grace", o.grace);
  o.video_fps = a.number("--video-fps", o.video_fps);
  o.frame_period = a.number("--frame-period", o.frame_period);
  o.verbose = a.flag("--verbose");
  o.render_only = a.flag("--render-only");
  o.patrol = a.flag("--patrol");
  a.finish();
  const auto positive = [](const char* name, double v) {
    if (!(v > 0.0)) throw tools::CliError(std::string(name) + ": expected a positive number");
  };
  positive("--time-limit", o.time_limit);
  positive("--start-timeout", o.start_timeout);
  positive("--map-resolution", o.map_resolution);
  positive("--grace", o.grace);
  positive("--video-fps", o.video_fps);
  positive("--frame-period", o.frame_period);
  positive("--fault-hold", o.fault_hold);
  // Checked here, before any process starts, by the rule pecman-central
  // applies to planning.planner.clearance when it loads the config we write.
  if (o.clearance) {
    planner::Params central_planner;
    central_planner.clearance = *o.clearance;
    if (auto v = central_planner.validate(); !v) throw tools::CliError("--clearance: " + v.error().message);
  }
  if (!(o.dds_drop >= 0.0 && o.dds_drop <= 1.0)) throw tools::CliError("--dds-drop: expected a probability in [0, 1]");
  if (!(o.auto_reset_delay >= 0.0)) throw tools::CliError("--reset-delay: expected >= 0");
  for (const FaultSpec& f : o.faults) {
    if (f.robot.empty()) continue;
    const std::string prefix = "robot";
    const int k = f.robot.rfind(prefix, 0) == 0 ? std::atoi(f.robot.c_str() + prefix.size()) : 0;
    if (k < 1 || k > o.robots || f.robot != prefix + std::to_string(k)) {
      throw tools::CliError("--fault: '" + f.text + "': no robot '" + f.robot + "' (robot1..robot" +
                            std::to_string(o.robots) + ")");
    }
  }
  return o;
}

}  // namespace pecman::demo
