#include "onboard/app/config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

#include "onboard/app/yaml_section.hpp"
#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"
#include "shared/infra/yaml_document.hpp"
#include "shared/msg/dds/topic_names.hpp"

namespace pecman::onboard::app {
namespace {

struct ReasonName {
  const char* name;
  std::uint32_t bit;
};
constexpr ReasonName kReasonNames[] = {
    {"plan_stale", kReasonPlanStale},     {"central_lost", kReasonCentralLost},
    {"pose_stale", kReasonPoseStale},     {"obstacle_in_zone", kReasonObstacleInZone},
    {"scan_in_zone", kReasonScanInZone},  {"motor_lost", kReasonMotorLost},
    {"motor_fault", kReasonMotorFault},   {"bus_down", kReasonBusDown},
    {"bus_off", kReasonBusOff},           {"external", kReasonExternal},
};

bool validName(const std::string& s) {
  if (s.empty() || s.size() > 64 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

void readRobot(YamlSection& root, OnboardConfig& c, const ConfigOverrides& ov) {
  YamlSection s = root.section("robot");
  c.robot = s.text("name", c.robot);
  if (ov.robot) c.robot = *ov.robot;
  if (!validName(c.robot)) {
    s.fail("name", "expected a ROS name token (letter, then letters, digits or _; <= 64), got '" +
                       c.robot + "'" + (ov.robot ? " (from --robot)" : ""));
  }
  c.robot_radius = s.number("radius", c.robot_radius, 0.05, 5.0, "m");
  c.max_speed = s.number("max_speed", c.max_speed, 0.01, 10.0, "m/s");
  DiffDriveParams& d = c.control.drive;
  d.wheel_radius = s.number("wheel_radius", 0.1, 0.005, 2.0, "m");
  d.track_width = s.number("track_width", 0.5, 0.02, 5.0, "m");
  d.max_wheel_speed = s.number("max_wheel_speed", d.max_wheel_speed, 0.1, 1000.0, "rad/s");
  YamlSection m = s.section("lidar_mount");
  core::Pose2& lm = c.control.lidar_mount;
  lm.x = m.number("x", 0.0, -10.0, 10.0, "m");
  lm.y = m.number("y", 0.0, -10.0, 10.0, "m");
  lm.yaw = m.number("yaw", 0.0, -7.0, 7.0, "rad");
  m.finish();
  s.finish();
}

void readNames(YamlSection& root, OnboardConfig& c) {
  YamlSection f = root.section("frames");
  c.map_frame = expandRobot(f.text("map", "{robot}/map"), c.robot);
  c.scan_frame = expandRobot(f.text("scan", "{robot}/base_link"), c.robot);
  for (const auto& [k, v] : {std::pair<const char*, const std::string&>{"map", c.map_frame},
                              {"scan", c.scan_frame}}) {
    if (v.empty() || v[0] == '/') {
      f.fail(k, "expected a tf frame id without a leading '/', got '" + v + "'");
    }
  }
  f.finish();
  YamlSection t = root.section("topics");
  c.ns = expandRobot(t.text("namespace", "/{robot}"), c.robot);
  while (c.ns.size() > 1 && c.ns.back() == '/') c.ns.pop_back();
  if (auto n = dds::ddsTopicName(c.topic("plan")); !n) {
    t.fail("namespace", "'" + c.ns + "' does not make valid topic names: " + n.error().message);
  }
  c.central_heartbeat_topic = t.text("central_heartbeat", "/central/heartbeat");
  if (auto n = dds::ddsTopicName(c.central_heartbeat_topic); !n) {
    t.fail("central_heartbeat", n.error().message);
  }
  t.finish();
}

void readDds(YamlSection& root, OnboardConfig& c) {
  YamlSection s = root.section("dds");
  if (auto id = s.optInteger("domain_id", 0, 232)) c.domain_id = static_cast<std::uint32_t>(*id);
  c.dds_config = s.text("config", "");
  if (s.has("security")) {  // paths relative to the config file's directory, "{robot}" expanded
    YamlSection sec = s.section("security");
    dds::SecurityFiles f;
    for (std::size_t i = 0; i < dds::kSecurityConfigKeys.size(); ++i) {
      dds::securityField(f, i) = expandRobot(sec.text(dds::kSecurityConfigKeys[i], ""), c.robot);
    }
    sec.finish();
    const auto slash = c.source.rfind('/');
    if (slash != std::string::npos) f.base_dir = c.source.substr(0, slash + 1);
    c.dds_security = std::move(f);
  }
  c.publish_period = s.number("publish_period", c.publish_period, 0.005, 1.0, "s");
  c.heartbeat_period = s.number("heartbeat_period", c.heartbeat_period, 0.01, 10.0, "s");
  c.central_degraded_ok = s.boolean("central_degraded_ok", c.central_degraded_ok);
  s.finish();
}

void readFollower(YamlSection& root, OnboardConfig& c) {
  YamlSection s = root.section("follower");
  FollowerParams& f = c.control.follower;
  f.desired_speed = s.number("desired_speed", c.max_speed, 0.01, 10.0, "m/s");
  f.lookahead_time = s.number("lookahead_time", f.lookahead_time, 0.0, 10.0, "s");
  f.min_lookahead = s.number("min_lookahead", f.min_lookahead, 0.01, 10.0, "m");
  f.max_lookahead = s.number("max_lookahead", f.max_lookahead, 0.01, 20.0, "m");
  f.regulated_min_radius = s.number("regulated_min_radius", f.regulated_min_radius, 0.0, 100.0, "m");
  f.regulated_min_speed = s.number("regulated_min_speed", f.regulated_min_speed, 0.0, 10.0, "m/s");
  f.approach_distance = s.number("approach_distance", f.approach_distance, 0.0, 20.0, "m");
  f.min_approach_speed = s.number("min_approach_speed", f.min_approach_speed, 0.0, 10.0, "m/s");
  f.goal_tolerance = s.number("goal_tolerance", f.goal_tolerance, 0.001, 5.0, "m");
  f.max_w = s.number("max_w", f.max_w, 0.01, 20.0, "rad/s");
  f.rotate_min_angle = s.number("rotate_min_angle", f.rotate_min_angle, 0.0, 3.2, "rad");
  f.rotate_speed = s.number("rotate_speed", f.rotate_speed, 0.0, 20.0, "rad/s");
  f.max_reverse_distance = s.number("max_reverse_distance", f.max_reverse_distance, 0.0, 10.0, "m");
  f.search_distance = s.number("search_distance", f.search_distance, 0.1, 100.0, "m");
  f.path_capacity = static_cast<std::uint32_t>(s.integer("path_capacity", f.path_capacity, 2, 65536));
  if (f.min_lookahead > f.max_lookahead) s.fail("min_lookahead", "expected <= follower.max_lookahead");
  ClearanceParams& g = c.control.clearance;
  g.enabled = s.boolean("clearance_guard", g.enabled);
  g.body_radius = c.robot_radius;
  g.margin = s.number("clearance_margin", g.margin, 0.0, 5.0, "m");
  g.horizon = s.number("clearance_horizon", g.horizon, 0.0, 10.0, "s");
  g.max_scan_age = s.number("clearance_scan_age", g.max_scan_age, 0.01, 10.0, "s");
  g.max_points = static_cast<std::uint32_t>(s.integer("clearance_points", g.max_points, 16, 65536));
  s.finish();
}

std::uint32_t readEnabled(YamlSection& s) {
  const auto names = s.list("enabled", {"all"});
  if (names.empty()) {
    // [] would switch every e-stop source off and still report "ok".
    s.fail("enabled",
           "an empty list switches every e-stop source off; list the sources to keep "
           "(all, or e.g. [external, motor_fault])");
  }
  std::uint32_t mask = 0;
  for (const auto& n : names) {
    if (n == "all") {
      mask |= kReasonAll;
      continue;
    }
    bool found = false;
    for (const auto& r : kReasonNames) {
      if (n == r.name) {
        mask |= r.bit;
        found = true;
      }
    }
    if (!found) {
      std::string all = "all";
      for (const auto& r : kReasonNames) all += std::string(", ") + r.name;
      s.fail("enabled", "unknown e-stop source '" + n + "' (expected a list of: " + all + ")");
    }
  }
  return mask;
}

void readSupervisor(YamlSection& root, OnboardConfig& c) {
  YamlSection s = root.section("supervisor");
  SupervisorParams& p = c.control.supervisor;
  p.plan_timeout = s.number("plan_timeout", 1.0, 0.01, 60.0, "s");
  p.central_timeout = s.number("central_timeout", 0.150, 0.01, 60.0, "s");
  // Defaults follow a custom central_timeout; explicit values are checked.
  const double def_ramp = std::min(p.central_stop_ramp, p.central_timeout / 3.0);
  p.central_stop_ramp = s.number("central_stop_ramp", def_ramp, 0.0, 60.0, "s");
  if (p.central_stop_ramp >= p.central_timeout) {
    s.fail("central_stop_ramp", "expected < supervisor.central_timeout");
  }
  // A grace (latch) defaults to at least its timeout (stop).
  const auto grace = [&s](const char* key, double& v, double timeout, const char* timeout_key) {
    v = s.number(key, std::max(v, timeout), 0.01, 600.0, "s");
    if (v < timeout) s.fail(key, std::string("expected >= supervisor.") + timeout_key);
  };
  grace("central_grace", p.central_grace, p.central_timeout, "central_timeout");
  p.pose_timeout = s.number("pose_timeout", 0.5, 0.01, 60.0, "s");
  grace("pose_grace", p.pose_grace, p.pose_timeout, "pose_timeout");
  p.motor_timeout = s.number("motor_timeout", p.motor_timeout, 0.01, 60.0, "s");
  grace("motor_grace", p.motor_grace, p.motor_timeout, "motor_timeout");
  p.enabled = readEnabled(s);
  c.reset_clear_time = s.number("reset_clear_time", c.reset_clear_time, 0.0, 60.0, "s");
  c.reset_window = s.number("reset_window", c.reset_window, 0.01, 600.0, "s");
  if (c.reset_window < c.reset_clear_time) {
    s.fail("reset_window", "expected >= supervisor.reset_clear_time");
  }
  s.finish();
}

void readLimiterZone(YamlSection& root, OnboardConfig& c) {
  YamlSection s = root.section("limiter");
  LimiterParams& l = c.control.limiter;
  l.max_v = s.number("max_v", c.max_speed, 0.0, 10.0, "m/s");
  l.min_v = s.number("min_v", l.min_v, -10.0, 0.0, "m/s");
  l.max_w = s.number("max_w", l.max_w, 0.0, 20.0, "rad/s");
  l.max_accel = s.number("max_accel", l.max_accel, 0.01, 100.0, "m/s^2");
  l.max_decel = s.number("max_decel", l.max_decel, 0.01, 100.0, "m/s^2");
  l.max_jerk = s.number("max_jerk", l.max_jerk, 0.0, 1000.0, "m/s^3 (0 = off)");
  l.max_ang_accel = s.number("max_ang_accel", l.max_ang_accel, 0.01, 1000.0, "rad/s^2");
  l.max_ang_jerk = s.number("max_ang_jerk", l.max_ang_jerk, 0.0, 10000.0, "rad/s^3 (0 = off)");
  s.finish();
  YamlSection z = root.section("stop_zone");
  StopZoneParams& p = c.control.stop_zone;
  p.front = z.number("front", c.robot_radius, 0.0, 10.0, "m");
  p.length = z.number("length", p.length, 0.0, 10.0, "m");
  p.width = z.number("width", 2.0 * c.robot_radius, 0.01, 10.0, "m");
  p.time_headway = z.number("time_headway", p.time_headway, 0.0, 10.0, "s");
  p.predict_time = z.number("predict_time", p.predict_time, 0.0, 10.0, "s");
  p.min_points = static_cast<std::uint32_t>(z.integer("min_points", p.min_points, 1, 100000));
  z.finish();
}

void readPerception(YamlSection& root, OnboardConfig& c) {
  YamlSection s = root.section("perception");
  perception::TrackerParams& t = c.tracker;
  t.residual_distance = s.number("residual_distance", t.residual_distance, 0.001, 5.0, "m");
  t.cluster_gap = s.number("cluster_gap", t.cluster_gap, 0.001, 5.0, "m");
  t.min_points = static_cast<std::uint32_t>(s.integer("min_points", t.min_points, 1, 10000));
  t.persistence = s.number("persistence", t.persistence, 0.0, 60.0, "s");
  t.max_cluster_radius = s.number("max_cluster_radius", t.max_cluster_radius, 0.01, 20.0, "m");
  t.min_radius = s.number("min_radius", t.min_radius, 0.0, 20.0, "m");
  t.association_gate = s.number("association_gate", t.association_gate, 0.001, 20.0, "m");
  t.track_timeout = s.number("track_timeout", t.track_timeout, 0.001, 60.0, "s");
  t.alpha = s.number("alpha", t.alpha, 0.001, 1.0, "");
  t.beta = s.number("beta", t.beta, 0.0, 1.0, "");
  t.max_points = static_cast<std::uint32_t>(s.integer("max_points", t.max_points, 1, 1 << 20));
  t.max_clusters = static_cast<std::uint32_t>(s.integer("max_clusters", t.max_clusters, 1, 65536));
  t.max_tracks = static_cast<std::uint32_t>(s.integer("max_tracks", t.max_tracks, 1, 4096));
  GridWallParams& g = c.grid;
  g.occupied_threshold = static_cast<int>(s.integer("occupied_threshold", g.occupied_threshold, 1, 100));
  g.max_walls = static_cast<std::uint32_t>(s.integer("max_walls", g.max_walls, 1, 1 << 24));
  g.index_cell_size = s.number("wall_index_cell", g.index_cell_size, 0.05, 100.0, "m");
  g.max_cells = static_cast<std::uint64_t>(s.integer("max_map_cells", static_cast<std::int64_t>(g.max_cells), 1, std::int64_t{1} << 32));
  c.require_map = s.boolean("require_map", c.require_map);
  c.max_scan_ranges = static_cast<std::uint32_t>(s.integer("max_scan_ranges", c.max_scan_ranges, 1, 65536));
  s.finish();
  if (auto v = t.validate(); !v) s.fail("min_radius", v.error().message);
}

void readCan(YamlSection& root, OnboardConfig& c) {
  YamlSection s = root.section("can");
  const std::string bus = expandRobot(s.text("bus", ""), c.robot);
  const std::string iface = s.text("interface", "");
  if (!bus.empty()) {
    if (bus.rfind("socketcan:", 0) != 0 && bus.rfind("unix:", 0) != 0) {
      s.fail("bus", "expected socketcan:IFACE or unix:DIR, got '" + bus + "'");
    }
    if (!iface.empty() && bus != "socketcan:" + iface) {
      s.fail("bus", "'" + bus + "' disagrees with can.interface '" + iface + "'");
    }
    c.can_bus = bus;
  } else {
    c.can_bus = "socketcan:" + (iface.empty() ? std::string("can0") : iface);
  }
  c.can_bitrate = static_cast<std::uint32_t>(s.integer("bitrate", c.can_bitrate, 10000, 1000000));
  c.can_restart_ms = static_cast<std::uint32_t>(s.integer("restart_ms", c.can_restart_ms, 0, 60000));
  MotorLinkParams& m = c.control.motor;
  const auto profile = can::parseProfile(s.choice("profile", "pecman", {"pecman", "odrive"}));
  m.profile = *profile;
  m.native_node = static_cast<std::uint8_t>(s.integer("node", m.native_node, 1, 15));
  m.odrive_left_node = static_cast<std::uint8_t>(s.integer("left_node", m.odrive_left_node, 0, 63));
  m.odrive_right_node = static_cast<std::uint8_t>(s.integer("right_node", m.odrive_right_node, 0, 63));
  if (m.odrive_left_node == m.odrive_right_node) s.fail("right_node", "expected a node != can.left_node");
  m.gear_ratio = s.number("gear_ratio", m.gear_ratio, 1e-3, 1e3, "motor rev per wheel rev");
  m.left_sign = static_cast<int>(s.integer("left_sign", m.left_sign, -1, 1));
  m.right_sign = static_cast<int>(s.integer("right_sign", m.right_sign, -1, 1));
  if (m.left_sign == 0) s.fail("left_sign", "expected 1 or -1");
  if (m.right_sign == 0) s.fail("right_sign", "expected 1 or -1");
  m.odrive_input_mode = s.choice("input_mode", "passthrough", {"passthrough", "vel_ramp"}) == "vel_ramp"
                            ? can::odrive::InputMode::kVelRamp
                            : can::odrive::InputMode::kPassthrough;
  m.odrive_send_estop = s.boolean("send_estop", m.odrive_send_estop);
  m.host_heartbeat_period = s.number("host_heartbeat_period", m.host_heartbeat_period, 0.01, 10.0, "s");
  m.rearm_period = s.number("rearm_period", m.rearm_period, 0.01, 60.0, "s");
  s.finish();
}

void readThreads(YamlSection& root, OnboardConfig& c) {
  YamlSection s = root.section("control");
  c.control.rate_hz = s.number("rate_hz", c.control.rate_hz, 1.0, 1000.0, "Hz");
  s.finish();
  YamlSection t = root.section("threads");
  const std::string rt = t.choice("realtime", "auto", {"off", "auto", "on"});
  c.realtime = rt == "on" ? Realtime::kOn : rt == "off" ? Realtime::kOff : Realtime::kAuto;
  c.control_priority = static_cast<int>(t.integer("control_priority", c.control_priority, 1, 99));
  c.can_rx_priority = static_cast<int>(t.integer("can_rx_priority", c.can_rx_priority, 1, 99));
  c.lock_memory = t.boolean("lock_memory", c.lock_memory);
  t.finish();
}

}  // namespace

std::string expandRobot(std::string_view s, std::string_view robot) {
  std::string out;
  constexpr std::string_view kKey = "{robot}";
  for (std::size_t i = 0; i < s.size();) {
    if (s.substr(i, kKey.size()) == kKey) {
      out += robot;
      i += kKey.size();
    } else {
      out += s[i++];
    }
  }
  return out;
}

std::string OnboardConfig::topic(std::string_view name) const {
  return (ns == "/" ? std::string() : ns) + "/" + std::string(name);
}

core::Result<LogLevel> parseLogLevel(std::string_view s) {
  if (s == "error") return LogLevel::kError;
  if (s == "warn" || s == "warning") return LogLevel::kWarn;
  if (s == "info") return LogLevel::kInfo;
  if (s == "debug") return LogLevel::kDebug;
  return core::makeError("log level '" + std::string(s) + "': expected error, warn, info or debug");
}

const char* toString(LogLevel l) {
  switch (l) {
    case LogLevel::kError: return "error";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kInfo: return "info";
    case LogLevel::kDebug: return "debug";
  }
  return "?";
}

core::Result<OnboardConfig> parseConfig(std::string_view yaml, std::string_view source,
                                        const ConfigOverrides& ov) {
  OnboardConfig c;
  c.source = std::string(source);
  auto doc = infra::parseYaml(yaml, source);  // duplicate keys refused here
  if (!doc) return doc.error();
  try {
    YamlSection root(doc->root(), "", c.source);
    readRobot(root, c, ov);
    readNames(root, c);
    readDds(root, c);
    readThreads(root, c);
    readFollower(root, c);
    readSupervisor(root, c);
    readLimiterZone(root, c);
    readPerception(root, c);
    readCan(root, c);
    root.finish();
  } catch (const ConfigError& e) {
    return infra::printableError(core::makeError(e.what()));
  }
  // Backstop: the cores' own checks (cross-field rules).
  if (auto v = c.control.validate(); !v) {
    return infra::printableError(core::makeError(c.source + ": " + v.error().message));
  }
  return c;
}

core::Result<OnboardConfig> loadConfig(const std::string& path, const ConfigOverrides& ov) {
  // Regular files only (a directory, FIFO or /dev/zero is refused, never
  // read); a 0-byte file is a truncated or unwritten config (an empty
  // *document* still means "all defaults").
  auto text = infra::readRegularFile(path, infra::kMaxConfigBytes);
  if (!text) return text.error();
  if (text->empty()) {
    return core::makeError(infra::printable(path) +
                           ": the config file is empty (expected at least robot.name; "
                           "write '{}' for all defaults)");
  }
  return parseConfig(*text, path, ov);
}

std::string describe(const OnboardConfig& c) {
  std::ostringstream o;
  const ControlParams& p = c.control;
  o << "robot " << c.robot << ": topics " << c.ns << "/{plan,coord,tracked_pose,map,scan,estop} + "
    << c.central_heartbeat_topic << ", frames " << c.map_frame << " / " << c.scan_frame << "\n"
    << "  can " << c.can_bus << " profile " << can::toString(p.motor.profile)
    << ", wheels r=" << p.drive.wheel_radius << " m track=" << p.drive.track_width << " m\n"
    << "  control " << p.rate_hz << " Hz, timeouts plan " << p.supervisor.plan_timeout
    << " s central " << p.supervisor.central_timeout << " s (ramp "
    << p.supervisor.central_stop_ramp << " s, latch after " << p.supervisor.central_grace
    << " s) pose " << p.supervisor.pose_timeout << " s (latch after " << p.supervisor.pose_grace
    << " s) motor " << p.supervisor.motor_timeout << " s (latch after " << p.supervisor.motor_grace
    << " s), e-stop sources 0x" << std::hex
    << p.supervisor.enabled << std::dec << ", reset after " << c.reset_clear_time << " s clear\n"
    << "  speed " << p.limiter.max_v << " m/s (follower " << p.follower.desired_speed
    << "), stop zone " << p.stop_zone.front << "+" << p.stop_zone.length << " m x "
    << p.stop_zone.width << " m";
  return o.str();
}

}  // namespace pecman::onboard::app
