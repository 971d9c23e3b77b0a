// Config loader and CLI of pecman-onboard: defaults, the shipped file,
// {robot} templates, and that every error names the key (and line).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "onboard/app/cli.hpp"
#include "onboard/app/config.hpp"

namespace pecman::onboard::app {
namespace {

OnboardConfig parseOk(const std::string& yaml, const ConfigOverrides& ov = {}) {
  auto c = parseConfig(yaml, "t.yaml", ov);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
  return c.ok() ? *c : OnboardConfig{};
}

std::string parseError(const std::string& yaml) {
  auto c = parseConfig(yaml, "t.yaml");
  EXPECT_FALSE(c.ok()) << "accepted:\n" << yaml;
  return c.ok() ? std::string() : c.error().message;
}

TEST(AppConfig, EmptyDocumentGivesContractDefaults) {
  const OnboardConfig c = parseOk("");
  EXPECT_EQ(c.robot, "robot1");
  EXPECT_EQ(c.map_frame, "robot1/map");
  EXPECT_EQ(c.scan_frame, "robot1/base_link");
  EXPECT_EQ(c.topic("plan"), "/robot1/plan");
  EXPECT_EQ(c.central_heartbeat_topic, "/central/heartbeat");
  EXPECT_EQ(c.can_bus, "socketcan:can0");
  EXPECT_DOUBLE_EQ(c.control.rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_timeout, 0.150);
  EXPECT_DOUBLE_EQ(c.control.supervisor.plan_timeout, 1.0);
  EXPECT_DOUBLE_EQ(c.control.supervisor.pose_timeout, 0.5);
  EXPECT_DOUBLE_EQ(c.control.drive.wheel_radius, 0.1);
  EXPECT_DOUBLE_EQ(c.control.drive.track_width, 0.5);
  EXPECT_DOUBLE_EQ(c.control.limiter.max_v, 1.0);          // robot.max_speed
  EXPECT_DOUBLE_EQ(c.control.follower.desired_speed, 1.0);
  EXPECT_DOUBLE_EQ(c.control.stop_zone.front, 0.5);        // robot.radius
  EXPECT_DOUBLE_EQ(c.control.stop_zone.width, 1.0);        // 2 * robot.radius
  EXPECT_DOUBLE_EQ(c.control.stop_zone.predict_time, 0.6);
  EXPECT_EQ(c.control.supervisor.enabled, static_cast<std::uint32_t>(kReasonAll));
  EXPECT_EQ(c.control.motor.profile, can::Profile::kNative);
}

TEST(AppConfig, ShippedConfigParsesAndEqualsTheDefaults) {
  auto c = loadConfig(std::string(PECMAN_SOURCE_DIR) + "/config/onboard.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  const OnboardConfig d = parseOk("");
  EXPECT_EQ(c->robot, d.robot);
  EXPECT_EQ(c->can_bus, d.can_bus);
  EXPECT_EQ(c->control.follower.path_capacity, d.control.follower.path_capacity);
  EXPECT_DOUBLE_EQ(c->control.limiter.max_decel, d.control.limiter.max_decel);
  EXPECT_DOUBLE_EQ(c->tracker.residual_distance, d.tracker.residual_distance);
  EXPECT_EQ(c->grid.max_cells, d.grid.max_cells);
  EXPECT_EQ(c->realtime, Realtime::kAuto);
}

TEST(AppConfig, RobotOverrideFollowsEveryTemplate) {
  const std::string yaml =
      "robot: {name: robot1}\n"
      "can:\n  bus: unix:/tmp/pecman-demo/{robot}-can\n";
  ConfigOverrides ov;
  ov.robot = "robot7";
  const OnboardConfig c = parseOk(yaml, ov);
  EXPECT_EQ(c.robot, "robot7");
  EXPECT_EQ(c.can_bus, "unix:/tmp/pecman-demo/robot7-can");
  EXPECT_EQ(c.map_frame, "robot7/map");
  EXPECT_EQ(c.topic("estop_state"), "/robot7/estop_state");
  EXPECT_EQ(expandRobot("{robot}/{robot}", "r2"), "r2/r2");
}

TEST(AppConfig, ValuesReachTheCoreParams) {
  const OnboardConfig c = parseOk(
      "control: {rate_hz: 100}\n"
      "supervisor:\n  central_timeout: 0.2\n  enabled: [central_lost, external]\n"
      "can:\n  interface: vcan0\n  profile: odrive\n  left_node: 3\n  right_node: 4\n"
      "  input_mode: vel_ramp\n  gear_ratio: 9.5\n"
      "limiter: {max_v: 0.4}\nfollower: {lookahead_time: 2.0}\n"
      "perception: {min_points: 5, occupied_threshold: 50}\n"
      "threads: {realtime: off}\n");
  EXPECT_DOUBLE_EQ(c.control.rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_timeout, 0.2);
  EXPECT_EQ(c.control.supervisor.enabled, static_cast<std::uint32_t>(kReasonCentralLost | kReasonExternal));
  EXPECT_EQ(c.can_bus, "socketcan:vcan0");
  EXPECT_EQ(c.control.motor.profile, can::Profile::kODrive);
  EXPECT_EQ(c.control.motor.odrive_left_node, 3);
  EXPECT_EQ(c.control.motor.odrive_right_node, 4);
  EXPECT_EQ(c.control.motor.odrive_input_mode, can::odrive::InputMode::kVelRamp);
  EXPECT_DOUBLE_EQ(c.control.motor.gear_ratio, 9.5);
  EXPECT_DOUBLE_EQ(c.control.limiter.max_v, 0.4);
  EXPECT_DOUBLE_EQ(c.control.follower.lookahead_time, 2.0);
  EXPECT_EQ(c.tracker.min_points, 5u);
  EXPECT_EQ(c.grid.occupied_threshold, 50);
  EXPECT_EQ(c.realtime, Realtime::kOff);
}

struct BadCase {
  const char* yaml;
  const char* want;  // substring of the error
};

TEST(AppConfig, ErrorsNameTheKeyAndLine) {
  const BadCase cases[] = {
      {"robot:\n  nmae: x\n", "t.yaml:2: robot.nmae: unknown key"},
      {"folower:\n  x: 1\n", "t.yaml:1: folower: unknown key"},
      {"follower:\n  lookahead_time: fast\n", "t.yaml:2: follower.lookahead_time: expected a number in [0, 10] s, got 'fast'"},
      {"supervisor:\n  central_timeout: -1\n", "supervisor.central_timeout: expected a number in [0.01, 60] s, got '-1'"},
      {"supervisor:\n  enabled: [central_lost, bogus]\n", "supervisor.enabled: unknown e-stop source 'bogus'"},
      {"can:\n  profile: vesc\n", "t.yaml:2: can.profile: expected one of pecman, odrive, got 'vesc'"},
      {"can:\n  bus: tcp:1234\n", "can.bus: expected socketcan:IFACE or unix:DIR"},
      {"can:\n  bus: socketcan:can1\n  interface: can0\n", "can.bus: 'socketcan:can1' disagrees with can.interface 'can0'"},
      {"can:\n  left_node: 2\n  right_node: 2\n", "can.right_node: expected a node != can.left_node"},
      {"can:\n  left_sign: 0\n", "can.left_sign: expected 1 or -1"},
      {"can:\n  node: 16\n", "can.node: expected an integer in [1, 15], got '16'"},
      {"robot: {name: 2robot}\n", "robot.name: expected a ROS name token"},
      {"follower: {min_lookahead: 2.0, max_lookahead: 1.0}\n", "follower.min_lookahead: expected <= follower.max_lookahead"},
      {"supervisor: {reset_clear_time: 3, reset_window: 1}\n", "supervisor.reset_window: expected >= supervisor.reset_clear_time"},
      {"frames: {map: /robot1/map}\n", "frames.map: expected a tf frame id without a leading '/'"},
      {"topics: {namespace: 'bad ns'}\n", "topics.namespace"},
      {"threads: {realtime: maybe}\n", "threads.realtime: expected one of off, auto, on"},
      {"dds: {domain_id: 300}\n", "dds.domain_id: expected an integer in [0, 232], got '300'"},
      {"robot: [1, 2]\n", "robot: expected a mapping"},
      {"robot:\n  name: [a\n", "t.yaml:3: YAML syntax"},
      {"perception: {max_walls: 0}\n", "perception.max_walls: expected an integer in [1,"},
  };
  for (const BadCase& bc : cases) {
    const std::string e = parseError(bc.yaml);
    EXPECT_NE(e.find(bc.want), std::string::npos) << "yaml:\n" << bc.yaml << "error: " << e;
  }
}

TEST(AppConfig, BadRobotOverrideIsBlamedOnTheOption) {
  ConfigOverrides ov;
  ov.robot = "robot-2";
  auto c = parseConfig("", "t.yaml", ov);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("(from --robot)"), std::string::npos) << c.error().message;
}

// Bad-input finding (tests/integration/cli): `--config DIR` and a 0-byte file
// were accepted as "all defaults" (robot1 on socketcan:can0).
TEST(AppConfig, DirectoryAndZeroByteFileAreRefused) {
  const std::string dir = ::testing::TempDir();
  auto d = loadConfig(dir);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find(": cannot open: it is a directory, expected a regular file"),
            std::string::npos)
      << d.error().message;
  const std::string empty = ::testing::TempDir() + "app_config_test_empty.yaml";
  { std::ofstream(empty, std::ios::trunc); }
  auto e = loadConfig(empty);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find(empty + ": the config file is empty"), std::string::npos) << e.error().message;
  { std::ofstream(empty, std::ios::trunc) << "{}\n"; }
  EXPECT_TRUE(loadConfig(empty).ok());
  std::remove(empty.c_str());
}

TEST(AppConfig, MissingFileIsNamed) {
  auto c = loadConfig("/nonexistent/onboard.yaml");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, "/nonexistent/onboard.yaml: cannot open: no such file");
}

TEST(AppConfig, DescribeMentionsRobotBusAndProfile) {
  const OnboardConfig c = parseOk("robot: {name: r9}\ncan: {bus: 'unix:/tmp/b', profile: odrive}\n");
  const std::string d = describe(c);
  EXPECT_NE(d.find("robot r9"), std::string::npos) << d;
  EXPECT_NE(d.find("unix:/tmp/b"), std::string::npos) << d;
  EXPECT_NE(d.find("odrive"), std::string::npos) << d;
}

std::vector<std::string> argv(std::initializer_list<const char*> a) {
  std::vector<std::string> v{"pecman-onboard"};
  for (const char* s : a) v.emplace_back(s);
  return v;
}

TEST(AppCli, ParsesAllOptions) {
  auto o = parseCli(argv({"--config", "/etc/pecman/onboard.yaml", "--robot=robot2", "--log-level", "debug"}));
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_EQ(o->config, "/etc/pecman/onboard.yaml");
  ASSERT_TRUE(o->robot.has_value());
  EXPECT_EQ(*o->robot, "robot2");
  EXPECT_EQ(o->log_level, LogLevel::kDebug);
  EXPECT_FALSE(o->check_config);
  auto c = parseCli(argv({"--check-config", "--config=x.yaml"}));
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(c->check_config);
  EXPECT_TRUE(parseCli(argv({"--help"}))->help);
}

TEST(AppCli, ErrorsNameTheOption) {
  const struct {
    std::vector<std::string> args;
    const char* want;
  } cases[] = {
      {argv({}), "--config FILE is required"},
      {argv({"--config"}), "--config: expected a YAML file"},
      {argv({"--config", "a.yaml", "--log-level", "loud"}), "--log-level: log level 'loud'"},
      {argv({"--config", "a.yaml", "--bogus"}), "unknown argument '--bogus'"},
      {argv({"--config", "a.yaml", "--robot"}), "--robot: expected a robot name"},
  };
  for (const auto& c : cases) {
    auto o = parseCli(c.args);
    ASSERT_FALSE(o.ok());
    EXPECT_NE(o.error().message.find(c.want), std::string::npos) << o.error().message;
  }
}

// Graded link loss keys (docs/ONBOARD.md "Link loss"): defaults, explicit
// values, defaults that follow a custom central_timeout, and the errors.
TEST(AppConfig, CentralLinkLossKeys) {
  OnboardConfig c = parseOk("{}\n");
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_stop_ramp, 0.05);
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_grace, 1.0);
  c = parseOk("supervisor: {central_timeout: 0.3, central_stop_ramp: 0.1, central_grace: 2.5}\n");
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_stop_ramp, 0.1);
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_grace, 2.5);
  c = parseOk("supervisor: {central_timeout: 0.03}\n");
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_stop_ramp, 0.01);
  c = parseOk("supervisor: {central_timeout: 5}\n");
  EXPECT_DOUBLE_EQ(c.control.supervisor.central_grace, 5.0);
  EXPECT_TRUE(c.control.validate().ok());
  EXPECT_DOUBLE_EQ(parseOk("{}\n").control.supervisor.motor_grace, 1.0);
  EXPECT_DOUBLE_EQ(parseOk("supervisor: {motor_timeout: 2}\n").control.supervisor.motor_grace, 2.0);
  EXPECT_DOUBLE_EQ(parseOk("supervisor: {motor_grace: 3}\n").control.supervisor.motor_grace, 3.0);
  const BadCase cases[] = {
      {"supervisor:\n  central_stop_ramp: 0.15\n",
       "t.yaml:2: supervisor.central_stop_ramp: expected < supervisor.central_timeout"},
      {"supervisor:\n  central_grace: 0.1\n",
       "t.yaml:2: supervisor.central_grace: expected >= supervisor.central_timeout"},
      {"supervisor:\n  central_stop_ramp: -0.01\n", "supervisor.central_stop_ramp: expected a number in [0, 60] s"},
      {"supervisor:\n  central_grace: .nan\n", "supervisor.central_grace: expected a number in [0.01, 600] s"},
      {"supervisor:\n  motor_grace: 0.2\n",
       "t.yaml:2: supervisor.motor_grace: expected >= supervisor.motor_timeout"},
  };
  for (const BadCase& bc : cases) {
    const std::string e = parseError(bc.yaml);
    EXPECT_NE(e.find(bc.want), std::string::npos) << "yaml:\n" << bc.yaml << "error: " << e;
  }
}

}  // namespace
}  // namespace pecman::onboard::app
