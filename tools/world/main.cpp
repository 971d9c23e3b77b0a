// pecman-world: the software-in-the-loop world for N robots (docs/WORLD.md).
//
//   pecman-world --config config/world.yaml [--record DIR] [--duration S]
//                [--domain N] [--check] [--quiet]
#include <cstdio>
#include <cstdlib>

#include "tools/sim/cli_args.hpp"
#include "tools/world/publisher.hpp"
#include "tools/world/world_builder.hpp"
#include "tools/world/world_node.hpp"

namespace {

using namespace pecman;

constexpr const char* kUsage = R"(usage: pecman-world --config FILE.yaml [options]
  --config FILE    world configuration (see docs/WORLD.md and config/world.yaml)
  --record DIR     write DIR/poses.csv, pedestrians.csv, collisions.csv, walls.txt and,
                   at exit, DIR/world-summary.json
  --duration S     stop after S seconds of simulated time (default: run until SIGINT/SIGTERM)
  --domain N       DDS domain id (overrides dds.domain_id and ROS_DOMAIN_ID)
  --check          load the config and build the world, print the robots, exit
  --quiet          no per-collision log lines
Publishes per robot R: /R/scan (sensor_msgs/LaserScan, R/base_link), /R/tracked_pose
(geometry_msgs/PoseStamped, R/map), /R/map (nav_msgs/OccupancyGrid, R/map); subscribes
/R/cmd_vel (geometry_msgs/Twist) for drive: cmd_vel, or listens on can.bus for drive: can.
)";

void printRobots(const world::WorldConfig& c, const world::BuiltWorld& w) {
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const auto& r = c.robots[i];
    const auto& s = w.starts[i];
    const auto t = world::RobotTopics::forRobot(r.name);
    std::printf("[%8.3f] %s: start (%.3f, %.3f, %.3f) in map, transform (%.3f, %.3f, %.3f)", 0.0, r.name.c_str(), s.x,
                s.y, s.yaw, r.transform.x, r.transform.y, r.transform.yaw);
    if (w.goals[i]) std::printf(", goal (%.3f, %.3f)", w.goals[i]->x(), w.goals[i]->y());
    if (r.drive == world::DriveMode::kCan) {
      std::printf(", drive can (%s on %s)", can::toString(r.can.profile), r.can.bus.c_str());
    } else {
      std::printf(", drive %s", t.cmd_vel.c_str());
    }
    std::printf("; %s %s %s\n", t.pose.c_str(), t.scan.c_str(), t.map.c_str());
  }
  std::fflush(stdout);
}

int run(int argc, char** argv) {
  tools::CliArgs a(argc, argv, 1);
  if (a.flag("--help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const std::string config_path = a.requiredText("--config");
  world::RunOptions o;
  o.record_dir = a.text("--record", "");
  o.duration = a.number("--duration", 0.0);
  if (!(o.duration >= 0.0)) throw tools::CliError("--duration expects seconds >= 0");
  if (const auto d = a.integer("--domain", 0, 232)) o.domain_id = static_cast<std::uint32_t>(*d);
  const bool check = a.flag("--check");
  o.quiet = a.flag("--quiet");
  a.finish();
  auto config = world::loadWorldConfig(config_path);
  if (!config) {
    std::fprintf(stderr, "pecman-world: %s\n", config.error().message.c_str());
    return 2;
  }
  auto built = world::buildWorld(*config);
  if (!built) {
    std::fprintf(stderr, "pecman-world: %s\n", built.error().message.c_str());
    return 2;
  }
  for (const std::string& w : built->warnings)
    std::fprintf(stderr, "pecman-world: warning: %s\n", w.c_str());
  printRobots(*config, *built);
  if (check) return 0;
  return world::runWorld(*config, std::move(built).value(), o);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tools::CliError& e) {
    std::fprintf(stderr, "pecman-world: %s\n%s", e.what(), kUsage);
    return 2;
  }
}
