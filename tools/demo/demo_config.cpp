#include "tools/demo/demo_config.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "shared/infra/yaml_document.hpp"
#include "shared/infra/yaml_scalar.hpp"
#include "tools/demo/demo_yaml.hpp"
#include "tools/sim/scenario.hpp"
#include "tools/world/world_builder.hpp"
#include "tools/world/world_config.hpp"

namespace pecman::demo {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The clearance pecman-central will plan with: --clearance, else the
// shipped config/central.yaml's planning.planner.clearance (0 if absent:
// the world builder then keeps the robot radius).
double centralClearance(const DemoOptions& o) {
  if (o.clearance) return *o.clearance;
  auto d = infra::loadYamlFile(o.repo_dir + "/config/central.yaml");
  if (!d) return 0.0;
  const infra::YamlNode c = d->root().find("planning").find("planner").find("clearance");
  const auto v = c.isScalar() ? infra::yamlNumber(c.text()) : std::nullopt;
  return v && std::isfinite(*v) && *v > 0.0 ? *v : 0.0;
}

std::string pose(const core::Pose2& p) { return "{x: " + num(p.x) + ", y: " + num(p.y) + ", yaw: " + num(p.yaw) + "}"; }

/// world.yaml without per-robot starts/goals (`resolved` = nullptr) or with them.
std::string worldText(const DemoOptions& o, const std::vector<DemoRobot>* resolved, const RunLayout& l) {
  std::ostringstream y;
  y << "# written by pecman-demo (tools/demo); docs/WORLD.md lists the keys\n";
  y << "world:\n";
  if (!o.walls_file.empty()) {
    y << "  walls: \"" << std::filesystem::absolute(o.walls_file).string() << "\"\n";
    // Automatic starts and goals central accepts as goals (the patrol sends
    // robots back to their starts; central refuses goals nearer a wall).
    y << "  start_clearance: " << num(centralClearance(o)) << "\n";
  } else {
    y << "  scenario: " << o.scenario << "\n";
  }
  y << "  seed: " << o.seed << "\n  goal_tolerance: 0.5\n";
  y << "time:\n  dt: 0.01\n  pose_rate: 50\n  record_period: 0.1\n";
  y << "lidar:\n  rays: 360\n  range_max: 10.0\n  rate: 10\n  noise_sigma: 0.01\n  seed: " << o.seed << "\n";
  y << "map:\n  resolution: " << num(o.map_resolution) << "\n  rate: 1.0\n";
  y << "pedestrians:\n  count: " << o.pedestrians << "\n  seed: " << o.seed << "\n";
  y << "robot:\n  radius: 0.5\n  wheel_radius: 0.1\n  track_width: 0.5\n  drive: can\n";
  y << "  can:\n    bus: \"unix:" << l.bus_root << "/{robot}-can\"\n    profile: pecman\n";
  y << "robots:\n";
  for (int i = 0; i < o.robots; ++i) {
    y << "  - name: robot" << (i + 1) << "\n";
    const auto k = static_cast<std::size_t>(i);
    if (!resolved && k < o.starts.size()) {
      const core::Vec2 d = o.goals[k] - o.starts[k];
      y << "    start: " << pose(core::Pose2{o.starts[k].x(), o.starts[k].y(), std::atan2(d.y(), d.x())}) << "\n";
      y << "    goal: {x: " << num(o.goals[k].x()) << ", y: " << num(o.goals[k].y()) << "}\n";
    }
    if (resolved) {
      const DemoRobot& r = (*resolved)[k];
      y << "    start: " << pose(r.start) << "\n";
      y << "    transform: " << pose(r.transform) << "\n";
      y << "    goal: {x: " << num(r.goal.x()) << ", y: " << num(r.goal.y()) << "}\n";
    }
  }
  y << "dds:\n  domain_id: " << l.domain << "\n  config: \"" << l.dds_uri << "\"\n";
  return y.str();
}

}  // namespace

core::Result<DemoWorld> resolveWorld(const DemoOptions& o) {
  RunLayout probe;
  probe.bus_root = "/tmp/unused";
  probe.dds_uri = "file:///unused.xml";
  const std::string text = worldText(o, nullptr, probe);
  return worldFromText(o, text, "pecman-demo world.yaml");
}

core::Result<DemoWorld> worldFromText(const DemoOptions& o, const std::string& text, const std::string& source) {
  auto cfg = world::parseWorldConfig(text, source, std::filesystem::current_path().string());
  if (!cfg) return core::makeError("world config: " + cfg.error().message);
  auto built = world::buildWorld(*cfg);
  if (!built) return core::makeError("world: " + built.error().message);
  DemoWorld w;
  w.name = built->name;
  w.walls = built->walls;
  w.goal_tolerance = cfg->world.goal_tolerance;
  if (o.walls_file.empty()) {
    if (const sim::ScenarioSpec* s = sim::findScenario(o.scenario)) {
      w.iterations = s->iterations;
      w.step = s->step;
    }
  }
  for (std::size_t i = 0; i < built->starts.size(); ++i) {
    if (!built->goals[i]) return core::makeError("world: robot" + std::to_string(i + 1) + " has no goal");
    DemoRobot r;
    r.name = cfg->robots[i].name;
    r.start = built->starts[i];
    r.goal = *built->goals[i];
    r.transform = r.start;
    w.robots.push_back(r);
  }
  return w;
}

std::string worldYaml(const DemoOptions& o, const DemoWorld& w, const RunLayout& l) {
  return worldText(o, &w.robots, l);
}

namespace {

// The shipped file (REPO/config/NAME): the demo runs with the one set of
// settings a robot gets and replaces only what a run must set (docs/DEMO.md
// "Settings").
core::Result<YamlTree> shipped(const DemoOptions& o, const char* name) {
  auto n = infra::loadYamlFile(o.repo_dir + "/config/" + name);
  if (!n) return core::makeError("shipped config: " + n.error().message);
  if (!n->root().isMap()) return core::makeError("shipped config " + o.repo_dir + "/config/" + name + ": not a mapping");
  return YamlTree::fromNode(n->root());
}

std::string emit(const YamlTree& n, const char* from, const std::string& replaced) {
  return std::string("# written by pecman-demo (tools/demo): config/") + from + " with only these keys set for the run:\n# " +
         replaced + "\n" + emitYaml(n);
}

YamlTree poseMap(const core::Pose2& p) {
  return YamlTree::flowMap({{"x", YamlTree::number(p.x)}, {"y", YamlTree::number(p.y)}, {"yaw", YamlTree::number(p.yaw)}});
}

YamlTree robotsList(const DemoWorld& w) {
  YamlTree robots;
  for (const DemoRobot& r : w.robots) {
    YamlTree n;
    n["name"] = YamlTree::text(r.name);
    n["transform"] = poseMap(r.transform);
    n["goal"] = YamlTree::flowList({YamlTree::number(r.goal.x()), YamlTree::number(r.goal.y())});
    robots.push(std::move(n));
  }
  return robots;
}

}  // namespace

core::Result<std::string> centralYaml(const DemoOptions& o, const DemoWorld& w, const RunLayout& l) {
  auto doc = shipped(o, "central.yaml");
  if (!doc) return doc.error();
  YamlTree& y = *doc;
  const core::Box& b = w.walls.bounds();
  y["dds"]["domain_id"] = YamlTree::integer(l.domain);
  y["dds"]["config"] = YamlTree::text(l.dds_uri);
  std::vector<YamlTree> bounds;
  for (const double v : {b.min.x() - 1, b.min.y() - 1, b.max.x() + 1, b.max.y() + 1}) bounds.push_back(YamlTree::number(v));
  y["planning"]["bounds"] = YamlTree::flowList(std::move(bounds));
  y["planning"]["seed"] = YamlTree::integer(static_cast<std::int64_t>(o.seed));
  y["planning"]["goal_tolerance"] = YamlTree::number(w.goal_tolerance);
  y["planning"]["planner"]["step"] = YamlTree::number(w.step);
  y["planning"]["planner"]["iterations"] = YamlTree::integer(w.iterations);
  std::string replaced =
      "dds.domain_id, dds.config, planning.bounds, planning.seed, planning.goal_tolerance, "
      "planning.planner.step/iterations (the scenario's), coord.seed, robots";
  if (o.clearance) {
    y["planning"]["planner"]["clearance"] = YamlTree::number(*o.clearance);
    replaced += ", planning.planner.clearance (--clearance)";
  }
  y["coord"]["seed"] = YamlTree::integer(static_cast<std::int64_t>(o.seed));
  y["robots"] = robotsList(w);
  return emit(y, "central.yaml", replaced);
}

core::Result<std::string> onboardYaml(const DemoOptions& o, const RunLayout& l) {
  auto doc = shipped(o, "onboard.yaml");
  if (!doc) return doc.error();
  YamlTree& y = *doc;
  y["dds"]["domain_id"] = YamlTree::integer(l.domain);
  y["dds"]["config"] = YamlTree::text(l.dds_uri);
  y["can"]["bus"] = YamlTree::text("unix:" + l.bus_root + "/{robot}-can");
  y["can"]["profile"] = YamlTree::text("pecman");
  std::string replaced = "dds.domain_id, dds.config, can.bus, can.profile (one file for every robot: "
                         "pecman-onboard --config onboard.yaml --robot robotK)";
  if (o.zone_estops && !*o.zone_estops) {
    std::vector<YamlTree> enabled;
    for (const char* s : {"plan_stale", "central_lost", "pose_stale", "motor_lost", "motor_fault", "bus_down",
                          "bus_off", "external"}) {
      enabled.push_back(YamlTree::text(s));
    }
    y["supervisor"]["enabled"] = YamlTree::flowList(std::move(enabled));
    replaced += ", supervisor.enabled (--zone-estops off)";
  }
  return emit(y, "onboard.yaml", replaced);
}

core::Result<void> writeConfigs(const DemoOptions& o, const DemoWorld& w, const RunLayout& l) {
  auto central = centralYaml(o, w, l);
  if (!central) return central.error();
  auto onboard = onboardYaml(o, l);
  if (!onboard) return onboard.error();
  const std::pair<const char*, std::string> files[] = {
      {"world.yaml", worldYaml(o, w, l)}, {"central.yaml", *central}, {"onboard.yaml", *onboard}};
  for (const auto& [name, text] : files) {
    const std::string path = l.config + "/" + name;
    std::ofstream out(path);
    out << text;
    if (!out) return core::makeError("cannot write " + path);
  }
  return {};
}

core::Result<std::uint32_t> claimDomain(std::optional<std::uint32_t> wanted) {
  constexpr const char* kDir = "/tmp/pecman-dds-domains";
  if (::mkdir(kDir, 0777) != 0 && errno != EEXIST) {
    return core::makeError(std::string("cannot create ") + kDir + ": " + std::strerror(errno));
  }
  ::chmod(kDir, 01777);
  const auto tryLock = [&](std::uint32_t id) {
    const std::string path = std::string(kDir) + "/" + std::to_string(id) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return false;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;  // kept open: held until exit
    ::close(fd);
    return false;
  };
  if (wanted) {
    if (*wanted > 232) return core::makeError("--domain: expected 0..232, got " + std::to_string(*wanted));
    if (!tryLock(*wanted)) return core::makeError("--domain " + std::to_string(*wanted) + ": held by another process");
    return *wanted;
  }
  constexpr std::uint32_t kFirst = 20, kLast = 101, n = kLast - kFirst + 1;
  const auto start = static_cast<std::uint32_t>(::getpid() * 7u) % n;
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t id = kFirst + (start + k) % n;
    if (tryLock(id)) return id;
  }
  return core::makeError("every DDS domain id 20..101 is held by another process");
}

}  // namespace pecman::demo
