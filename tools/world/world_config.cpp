#include "tools/world/world_config.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"
#include "shared/infra/yaml_document.hpp"
#include "tools/world/yaml_reader.hpp"

namespace pecman::world {
namespace {

constexpr std::size_t kMaxConfigBytes = infra::kMaxConfigBytes;
constexpr double kBig = 1e6;  // [m] largest coordinate accepted

std::string resolvePath(const std::string& p, const std::string& base_dir) {
  if (p.empty() || p.front() == '/' || base_dir.empty()) return p;
  return base_dir + "/" + p;
}

core::Pose2 readPose(YamlReader r, bool yaw_allowed) {
  core::Pose2 p;
  if (!r.has("x")) r.fail("x", "missing (expected a number [m])");
  if (!r.has("y")) r.fail("y", "missing (expected a number [m])");
  p.x = r.number("x", 0.0, -kBig, kBig);
  p.y = r.number("y", 0.0, -kBig, kBig);
  if (yaw_allowed) p.yaw = core::Pose2::normalizeAngle(r.number("yaw", 0.0, -100.0, 100.0));
  r.finish();
  return p;
}

void readCan(YamlReader r, CanParams& c) {
  c.bus = r.text("bus", c.bus);
  const std::string profile = r.choice("profile", can::toString(c.profile), {"pecman", "odrive"});
  c.profile = profile == "odrive" ? can::Profile::kODrive : can::Profile::kNative;
  c.node = static_cast<std::uint8_t>(r.integer("node", c.node, 1, 15));
  c.left_node = static_cast<std::uint8_t>(r.integer("left_node", c.left_node, 0, 63));
  c.right_node = static_cast<std::uint8_t>(r.integer("right_node", c.right_node, 0, 63));
  c.gear_ratio = r.number("gear_ratio", c.gear_ratio, 1e-3, 1e3);
  c.left_sign = static_cast<int>(r.integer("left_sign", c.left_sign, -1, 1));
  if (c.left_sign == 0) r.fail("left_sign", "expected 1 or -1, got 0");
  c.right_sign = static_cast<int>(r.integer("right_sign", c.right_sign, -1, 1));
  if (c.right_sign == 0) r.fail("right_sign", "expected 1 or -1, got 0");
  if (c.left_node == c.right_node) r.fail("right_node", "must differ from left_node");
  r.finish();
}

// The keys a robot entry shares with the `robot` defaults block.
void readRobotFields(YamlReader& r, RobotParams& p) {
  p.radius = r.number("radius", p.radius, 0.01, 10.0);
  p.wheel_radius = r.number("wheel_radius", p.wheel_radius, 1e-3, 10.0);
  p.track_width = r.number("track_width", p.track_width, 1e-3, 100.0);
  const std::string drive = r.choice("drive", toString(p.drive), {"cmd_vel", "can"});
  p.drive = drive == "can" ? DriveMode::kCan : DriveMode::kCmdVel;
  p.cmd_vel_timeout = r.number("cmd_vel_timeout", p.cmd_vel_timeout, 0.01, 3600.0);
  if (auto c = r.map("can")) readCan(*c, p.can);
}

bool validName(const std::string& n) {
  if (n.empty() || n.size() > 64 || !std::isalpha(static_cast<unsigned char>(n[0]))) return false;
  for (char ch : n) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') return false;
  }
  return true;
}

std::string substituteRobot(std::string s, const std::string& name) {
  for (std::size_t at = s.find("{robot}"); at != std::string::npos; at = s.find("{robot}", at + name.size())) {
    s.replace(at, 7, name);
  }
  return s;
}

void readWorld(YamlReader r, WorldSource& w, const std::string& base_dir) {
  w.scenario = r.text("scenario", "");
  w.seed = r.seed("seed", w.seed);
  w.walls_file = resolvePath(r.text("walls", ""), base_dir);
  w.map_yaml = resolvePath(r.text("map", ""), base_dir);
  w.unknown_is_wall = r.boolean("unknown_is_wall", w.unknown_is_wall);
  w.goal_tolerance = r.number("goal_tolerance", w.goal_tolerance, 0.0, 100.0);
  w.start_clearance = r.number("start_clearance", w.start_clearance, 0.0, 10.0);
  const int sources = !w.scenario.empty() + !w.walls_file.empty() + !w.map_yaml.empty();
  if (sources != 1) r.fail("scenario", "give exactly one of world.scenario, world.walls, world.map");
  r.finish();
}

void readSensors(YamlReader& root, WorldConfig& c) {
  if (auto t = root.map("time")) {
    c.time.dt = t->number("dt", c.time.dt, 1e-4, 0.1);
    c.time.max_catch_up = t->number("max_catch_up", c.time.max_catch_up, 0.0, 10.0);
    c.time.pose_rate = t->number("pose_rate", c.time.pose_rate, 1.0, 1000.0);
    c.time.record_period = t->number("record_period", c.time.record_period, 1e-3, 60.0);
    if (c.time.record_period < c.time.dt) t->fail("record_period", "must be >= time.dt");
    t->finish();
  }
  if (auto l = root.map("lidar")) {
    c.lidar.rays = static_cast<int>(l->integer("rays", c.lidar.rays, 1, 65536));
    c.lidar.range_min = l->number("range_min", c.lidar.range_min, 0.0, 1000.0);
    c.lidar.range_max = l->number("range_max", c.lidar.range_max, 1e-3, 1000.0);
    if (c.lidar.range_max <= c.lidar.range_min) l->fail("range_max", "must be > lidar.range_min");
    c.lidar.rate = l->number("rate", c.lidar.rate, 0.1, 200.0);
    c.lidar.noise_sigma = l->number("noise_sigma", c.lidar.noise_sigma, 0.0, 10.0);
    c.lidar.seed = l->seed("seed", c.lidar.seed);
    l->finish();
  }
  if (auto m = root.map("map")) {
    c.map.resolution = m->number("resolution", c.map.resolution, 0.01, 1.0);
    c.map.rate = m->number("rate", c.map.rate, 0.01, 100.0);
    c.map.margin = m->number("margin", c.map.margin, 0.0, 100.0);
    m->finish();
  }
  if (auto p = root.map("pedestrians")) {
    c.pedestrians.count = static_cast<int>(p->integer("count", c.pedestrians.count, 0, 10000));
    c.pedestrians.speed_min = p->number("speed_min", c.pedestrians.speed_min, 0.0, 20.0);
    c.pedestrians.speed_max = p->number("speed_max", c.pedestrians.speed_max, 0.0, 20.0);
    if (c.pedestrians.speed_max < c.pedestrians.speed_min) p->fail("speed_max", "must be >= pedestrians.speed_min");
    c.pedestrians.radius = p->number("radius", c.pedestrians.radius, 0.01, 10.0);
    c.pedestrians.seed = p->seed("seed", c.pedestrians.seed);
    p->finish();
  }
}

void readRobots(YamlReader& root, WorldConfig& c) {
  RobotParams defaults;
  if (auto d = root.map("robot")) {
    readRobotFields(*d, defaults);
    d->finish();
  }
  std::set<std::string> names;
  auto list = root.list("robots", true);
  if (list.empty()) root.fail("robots", "expected at least one robot");
  for (auto& r : list) {
    RobotParams p = defaults;
    if (!r.has("name")) r.fail("name", "missing (expected a robot name such as robot1)");
    p.name = r.text("name", "");
    if (!validName(p.name)) r.fail("name", "expected a letter then letters, digits or '_', got '" + p.name + "'");
    if (!names.insert(p.name).second) r.fail("name", "'" + p.name + "' is used twice");
    if (auto s = r.map("start")) p.start = readPose(*s, true);
    if (auto t = r.map("transform")) p.transform = readPose(*t, true);
    if (auto g = r.map("goal")) p.goal = readPose(*g, false).position();
    readRobotFields(r, p);
    p.can.bus = substituteRobot(p.can.bus, p.name);
    if (p.drive == DriveMode::kCan && p.can.bus.empty()) {
      r.fail("can", "drive: can needs can.bus (unix:DIR or socketcan:IFACE), here or in `robot`");
    }
    r.finish();
    c.robots.push_back(std::move(p));
  }
}

void readDds(YamlReader& root, WorldConfig& c, const std::string& base_dir) {
  auto d = root.map("dds");
  if (!d) return;
  if (auto id = d->optInteger("domain_id", 0, 232)) c.dds.domain_id = static_cast<std::uint32_t>(*id);
  std::string cfg = d->text("config", "");
  if (!cfg.empty() && cfg.front() != '<' && cfg.rfind("file://", 0) != 0) {
    cfg = resolvePath(cfg, base_dir);
    if (cfg.front() != '/') d->fail("config", "expected an absolute path, a file:// URI or XML text");
    cfg = "file://" + cfg;
  }
  c.dds.config = cfg;
  if (auto sec = d->map("security")) {  // relative paths against base_dir (the file's directory)
    dds::SecurityFiles f;
    for (std::size_t i = 0; i < dds::kSecurityConfigKeys.size(); ++i) {
      dds::securityField(f, i) = sec->text(dds::kSecurityConfigKeys[i], "");
    }
    sec->finish();
    f.base_dir = base_dir;
    c.dds.security = std::move(f);
  }
  d->finish();
}

}  // namespace

const char* toString(DriveMode m) { return m == DriveMode::kCan ? "can" : "cmd_vel"; }

core::Result<WorldConfig> parseWorldConfig(std::string_view yaml, std::string_view source,
                                           const std::string& base_dir) {
  const std::string src(source);
  auto parsed = infra::parseYaml(yaml, source, kMaxConfigBytes);  // duplicate keys refused here
  if (!parsed) return parsed.error();
  WorldConfig c;
  c.source = src;
  try {
    const infra::YamlNode doc = parsed->root();
    if (doc.isNull()) {
      return core::makeError(infra::printable(src) +
                             ": empty config (expected world: and robots:)");
    }
    YamlReader root(doc, "", src, 1);
    auto w = root.map("world");
    if (!w) root.fail("world", "missing (expected scenario+seed, walls or map)");
    readWorld(*w, c.world, base_dir);
    readSensors(root, c);
    readRobots(root, c);
    readDds(root, c, base_dir);
    root.finish();
  } catch (const ConfigError& e) {
    return infra::printableError(core::makeError(e.what()));
  }
  return c;
}

core::Result<WorldConfig> loadWorldConfig(const std::string& path) {
  // Regular files only, at most 1 MiB: a FIFO or /dev/zero is refused, never read.
  auto text = infra::readRegularFile(path, kMaxConfigBytes);
  if (!text) return text.error();
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  const std::string dir = ec ? std::string() : abs.parent_path().string();
  return parseWorldConfig(*text, path, dir);
}

}  // namespace pecman::world
