// World config loader: defaults, overrides, and errors that name the key.
#include <gtest/gtest.h>

#include <string>

#include "tools/world/world_config.hpp"

namespace pecman::world {
namespace {

constexpr const char* kMinimal = R"(
world:
  scenario: building
  seed: 7
robots:
  - name: robot1
  - name: robot2
)";

core::Result<WorldConfig> parse(const std::string& text) { return parseWorldConfig(text, "w.yaml", "/cfg"); }

std::string errorOf(const std::string& text) {
  const auto c = parse(text);
  return c ? std::string("(parsed)") : c.error().message;
}

TEST(WorldConfig, MinimalGetsTheDocumentedDefaults) {
  const auto c = parse(kMinimal);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->world.scenario, "building");
  EXPECT_EQ(c->world.seed, 7u);
  ASSERT_EQ(c->robots.size(), 2u);
  EXPECT_EQ(c->robots[1].name, "robot2");
  EXPECT_FALSE(c->robots[0].start.has_value());
  EXPECT_DOUBLE_EQ(c->robots[0].radius, 0.5);
  EXPECT_DOUBLE_EQ(c->robots[0].wheel_radius, 0.1);
  EXPECT_DOUBLE_EQ(c->robots[0].track_width, 0.5);
  EXPECT_EQ(c->robots[0].drive, DriveMode::kCmdVel);
  EXPECT_DOUBLE_EQ(c->time.dt, 0.01);
  EXPECT_EQ(c->lidar.rays, 360);
  EXPECT_DOUBLE_EQ(c->lidar.range_max, 10.0);
  EXPECT_DOUBLE_EQ(c->map.resolution, 0.05);
  EXPECT_EQ(c->pedestrians.count, 30);
  EXPECT_FALSE(c->dds.domain_id.has_value());
}

TEST(WorldConfig, RobotDefaultsAndPerRobotOverrides) {
  const auto c = parse(R"(
world: {walls: maps/box.walls}
robot:
  radius: 0.3
  drive: can
  can: {bus: "unix:/tmp/demo/{robot}-can", profile: odrive, gear_ratio: 2.5}
robots:
  - name: robot1
    start: {x: 1, y: 2, yaw: 1.5}
    transform: {x: 1, y: 2, yaw: 1.5}
    goal: {x: 8, y: 9}
  - name: robot2
    radius: 0.4
    drive: cmd_vel
    can: {profile: pecman, node: 3}
dds: {domain_id: 42, config: dds/loopback.xml}
)");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->world.walls_file, "/cfg/maps/box.walls");
  const RobotParams& r1 = c->robots[0];
  EXPECT_DOUBLE_EQ(r1.radius, 0.3);
  EXPECT_EQ(r1.drive, DriveMode::kCan);
  EXPECT_EQ(r1.can.bus, "unix:/tmp/demo/robot1-can");
  EXPECT_EQ(r1.can.profile, can::Profile::kODrive);
  EXPECT_DOUBLE_EQ(r1.can.gear_ratio, 2.5);
  ASSERT_TRUE(r1.start && r1.goal);
  EXPECT_DOUBLE_EQ(r1.start->yaw, 1.5);
  EXPECT_DOUBLE_EQ(r1.transform.y, 2.0);
  EXPECT_DOUBLE_EQ(r1.goal->x(), 8.0);
  const RobotParams& r2 = c->robots[1];
  EXPECT_DOUBLE_EQ(r2.radius, 0.4);
  EXPECT_EQ(r2.drive, DriveMode::kCmdVel);
  EXPECT_EQ(r2.can.profile, can::Profile::kNative);
  EXPECT_EQ(r2.can.node, 3);
  EXPECT_EQ(r2.can.bus, "unix:/tmp/demo/robot2-can");
  EXPECT_EQ(c->dds.domain_id, 42u);
  EXPECT_EQ(c->dds.config, "file:///cfg/dds/loopback.xml");
}

TEST(WorldConfig, WrongTypeNamesTheKeyPathAndLine) {
  const std::string e = errorOf(R"(world: {scenario: building}
robots:
  - name: robot1
  - name: robot2
    start:
      x: 1
      y: 2
      yaw: north
)");
  EXPECT_NE(e.find("w.yaml:8: robots[1].start.yaw: expected a number, got 'north'"), std::string::npos) << e;
}

TEST(WorldConfig, UnknownKeyIsAnErrorListingTheKnownOnes) {
  const std::string e = errorOf(R"(world: {scenario: building}
lidar: {rays: 360, rnage_max: 8}
robots: [{name: robot1}]
)");
  EXPECT_NE(e.find("lidar.rnage_max: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("range_max"), std::string::npos) << e;
}

TEST(WorldConfig, ErrorsNameTheOffendingKey) {
  const struct {
    const char* yaml;
    const char* expected;
  } cases[] = {
      {"robots: [{name: robot1}]", "world: missing"},
      {"world: {scenario: building, walls: a.walls}\nrobots: [{name: r1}]", "give exactly one of"},
      {"world: {scenario: building}", "robots: missing"},
      {"world: {scenario: building}\nrobots: []", "robots: expected at least one robot"},
      {"world: {scenario: building}\nrobots: [{name: r1}, {name: r1}]", "robots[1].name: 'r1' is used twice"},
      {"world: {scenario: building}\nrobots: [{name: 1robot}]", "robots[0].name: expected a letter"},
      {"world: {scenario: building}\nrobots: [{start: {x: 1, y: 1}}]", "robots[0].name: missing"},
      {"world: {scenario: building}\nrobots: [{name: r1, drive: can}]", "robots[0].can: drive: can needs can.bus"},
      {"world: {scenario: building}\nrobots: [{name: r1, drive: ros}]", "robots[0].drive: expected one of cmd_vel, can"},
      {"world: {scenario: building}\nrobots: [{name: r1, can: {bus: 'unix:/x', profile: canopen}}]",
       "robots[0].can.profile: expected one of pecman, odrive"},
      {"world: {scenario: building}\nrobots: [{name: r1, can: {left_node: 2, right_node: 2}}]",
       "robots[0].can.right_node: must differ from left_node"},
      {"world: {scenario: building}\nrobots: [{name: r1, can: {left_sign: 0}}]", "robots[0].can.left_sign: expected 1 or -1"},
      {"world: {scenario: building}\nrobots: [{name: r1, start: {x: 1}}]", "robots[0].start.y: missing"},
      {"world: {scenario: building}\ntime: {dt: 0}\nrobots: [{name: r1}]", "time.dt: expected a value in"},
      {"world: {scenario: building}\nlidar: {range_min: 5, range_max: 4}\nrobots: [{name: r1}]",
       "lidar.range_max: must be > lidar.range_min"},
      {"world: {scenario: building}\npedestrians: {speed_min: 2, speed_max: 1}\nrobots: [{name: r1}]",
       "pedestrians.speed_max: must be >= pedestrians.speed_min"},
      {"world: {scenario: building}\nlidar: {rays: 3.5}\nrobots: [{name: r1}]", "lidar.rays: expected a whole number"},
      {"world: {scenario: building}\ndds: {domain_id: 300}\nrobots: [{name: r1}]", "dds.domain_id: expected a whole number in [0, 232]"},
      {"world: {scenario: building}\nrobots: {name: r1}", "robots: expected a list"},
      {"world: [1, 2]\nrobots: [{name: r1}]", "world: expected a mapping"},
      {"world: {scenario: building}\nrobots: [{name: r1}]\nextra: 1", "extra: unknown key"},
      {"world: {scenario: building\nrobots: [", "YAML syntax"},
      {"", "empty config"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c.yaml);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "yaml:\n" << c.yaml << "\nerror: " << e;
    EXPECT_EQ(e.rfind("w.yaml", 0), 0u) << e;  // every error names the file first
  }
}

TEST(WorldConfig, LoadFileErrorNamesThePath) {
  const auto c = loadWorldConfig("/nonexistent/world.yaml");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("/nonexistent/world.yaml"), std::string::npos);
}

TEST(WorldConfig, ShippedConfigsParse) {
  for (const char* f : {"/config/world.yaml", "/config/examples/world-cmd-vel.yaml", "/config/examples/world-walls.yaml",
                        "/config/examples/world-map.yaml"}) {
    const auto c = loadWorldConfig(std::string(PECMAN_SOURCE_DIR) + f);
    EXPECT_TRUE(c.ok()) << f << ": " << c.error().message;
  }
}

}  // namespace
}  // namespace pecman::world
