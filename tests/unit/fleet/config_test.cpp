// Config parsing and validation: defaults, every section, and errors that
// name the offending key.
#include <gtest/gtest.h>

#include <string>

#include "central/fleet/config.hpp"

namespace pecman::fleet {
namespace {

const char* kMinimal = "robots:\n  - name: robot1\n";

std::string errorOf(const std::string& yaml) {
  auto c = parseConfig(yaml, "t.yaml");
  return c ? std::string("<no error>") : c.error().message;
}

TEST(FleetConfig, MinimalConfigTakesThePaperDefaults) {
  auto c = parseConfig(kMinimal, "t.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->robots.size(), 1u);
  EXPECT_EQ(c->robots[0].name, "robot1");
  EXPECT_FALSE(c->robots[0].goal.has_value());
  EXPECT_EQ(c->mode, MapMode::kShared);
  EXPECT_EQ(c->planner.strategy, planner::Strategy::kLazyEager);
  EXPECT_DOUBLE_EQ(c->planner.step, planner::Params{}.step);
  EXPECT_EQ(c->planner.iterations, planner::Params{}.iterations);
  EXPECT_DOUBLE_EQ(c->coord.flee_radius, 5.0);
  EXPECT_DOUBLE_EQ(c->rates.control_hz, 20.0);
  EXPECT_DOUBLE_EQ(c->rates.heartbeat_hz, 20.0);
  EXPECT_EQ(c->robotFrame(0), "robot1/map");
}

TEST(FleetConfig, ReadsEverySection) {
  const std::string yaml = R"(
log_level: debug
dds: {domain_id: 42, config: "file:///x.xml"}
planning:
  frame: world
  bounds: [-5, -6, 7, 8]
  wall_cell: 0.5
  mode: independent
  strategy: swift
  seed: 9
  goal_tolerance: 0.3
  planner: {step: 1.5, iterations: 300, clearance: 0.4, swift_radius: 4}
robot: {radius: 0.3, max_speed: 2}
rates: {control_hz: 10, heartbeat_hz: 5, markers_hz: 0, plan_republish_s: 0.2}
timeouts: {pose_lost_s: 2, lost_obstacle_s: 0, stuck_s: 12}
ingest: {tolerance: 0.1, closing_cells: 1, max_grid_cells: 1000}
coord: {enabled: false, flee_radius: 3, weights: {distance: -2}}
threads: {planner_workers: 1, max_threads: 8}
robots:
  - name: a
    transform: {x: 1, y: 2, yaw: 0.5}
    goal: [3, 4]
    criticality: 2
  - {name: b_2}
)";
  auto c = parseConfig(yaml, "t.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->log_level, "debug");
  EXPECT_EQ(c->dds_domain, 42u);
  EXPECT_EQ(c->dds_config, "file:///x.xml");
  EXPECT_EQ(c->planning_frame, "world");
  EXPECT_DOUBLE_EQ(c->bounds.min.x(), -5.0);
  EXPECT_DOUBLE_EQ(c->bounds.max.y(), 8.0);
  EXPECT_EQ(c->mode, MapMode::kIndependent);
  EXPECT_EQ(c->planner.strategy, planner::Strategy::kSwift);
  EXPECT_EQ(c->planner.iterations, 300);
  EXPECT_DOUBLE_EQ(c->planner.step, 1.5);
  EXPECT_EQ(c->seed, 9u);
  EXPECT_DOUBLE_EQ(c->robot_radius, 0.3);
  EXPECT_DOUBLE_EQ(c->rates.control_hz, 10.0);
  EXPECT_DOUBLE_EQ(c->timeouts.pose_lost_s, 2.0);
  EXPECT_DOUBLE_EQ(c->timeouts.stuck_s, 12.0);
  EXPECT_EQ(c->ingest.extract.closing_cells, 1);
  EXPECT_EQ(c->ingest.max_grid_cells, 1000u);
  EXPECT_FALSE(c->coord_enabled);
  EXPECT_DOUBLE_EQ(c->coord.weights.distance, -2.0);
  EXPECT_EQ(c->threads.planner_workers, 1);
  ASSERT_EQ(c->robots.size(), 2u);
  EXPECT_DOUBLE_EQ(c->robots[0].transform.yaw, 0.5);
  ASSERT_TRUE(c->robots[0].goal.has_value());
  EXPECT_DOUBLE_EQ(c->robots[0].goal->y(), 4.0);
  EXPECT_DOUBLE_EQ(c->robots[0].criticality, 2.0);
  EXPECT_EQ(c->robotIndex("b_2"), 1);
  EXPECT_EQ(c->robotIndex("nobody"), -1);
}

struct BadCase {
  const char* yaml;
  const char* key;  // must appear in the message
};

TEST(FleetConfig, EachErrorNamesTheKey) {
  const BadCase cases[] = {
      {"robots: []\n", "robots"},
      {"planning: {mode: shared}\n", "robots"},
      {"robots:\n  - {transform: {x: 1}}\n", "robots[0].name"},
      {"robots:\n  - {name: 1robot}\n", "robots[0].name"},
      {"robots:\n  - {name: r}\n  - {name: r}\n", "robots[1].name"},
      {"robots:\n  - {name: r, transform: {x: 0, y: 0, yaw: north}}\n", "robots[0].transform.yaw"},
      {"robots:\n  - {name: r, transform: {x: 0, z: 0}}\n", "robots[0].transform.z"},
      {"robots:\n  - {name: r, goal: [1]}\n", "robots[0].goal"},
      {"robots:\n  - {name: r, goal: [1, .nan]}\n", "robots[0].goal[1]"},
      {"robots:\n  - {name: r, goal: [1000, 0]}\n", "robots[0].goal"},
      {"planning: {mode: solo}\nrobots: [{name: r}]\n", "planning.mode"},
      {"planning: {strategy: fast}\nrobots: [{name: r}]\n", "planning.strategy"},
      {"planning: {bounds: [0, 0, -1, 5]}\nrobots: [{name: r}]\n", "planning.bounds"},
      {"planning: {bounds: [0, 0, 1]}\nrobots: [{name: r}]\n", "planning.bounds"},
      {"planning: {planner: {iterations: -3}}\nrobots: [{name: r}]\n", "planning.planner.iterations"},
      {"planning: {planner: {step: 0}}\nrobots: [{name: r}]\n", "planning.planner"},
      {"planning: {planner: {stepp: 1}}\nrobots: [{name: r}]\n", "planning.planner.stepp"},
      {"planning: {wall_cell: -1}\nrobots: [{name: r}]\n", "planning.wall_cell"},
      {"rates: {control_hz: 0}\nrobots: [{name: r}]\n", "rates.control_hz"},
      {"rates: {heartbeat_hz: fast}\nrobots: [{name: r}]\n", "rates.heartbeat_hz"},
      {"rates: {markers_hz: -1}\nrobots: [{name: r}]\n", "rates.markers_hz"},
      {"timeouts: {pose_lost_s: 0}\nrobots: [{name: r}]\n", "timeouts.pose_lost_s"},
      {"timeouts: {stuck_s: -1}\nrobots: [{name: r}]\n", "timeouts.stuck_s"},
      {"dds: {domain_id: 300}\nrobots: [{name: r}]\n", "dds.domain_id"},
      {"coord: {enabled: maybe}\nrobots: [{name: r}]\n", "coord.enabled"},
      {"coord: {flee_radius: -1}\nrobots: [{name: r}]\n", "coord"},
      {"coord: {weights: {speed: 1}}\nrobots: [{name: r}]\n", "coord.weights.speed"},
      {"ingest: {closing_cells: 100}\nrobots: [{name: r}]\n", "ingest.closing_cells"},
      {"threads: {planner_workers: -1}\nrobots: [{name: r}]\n", "threads.planner_workers"},
      {"threads: {max_threads: 4}\nrobots: [{name: a}, {name: b}]\n", "threads.max_threads"},
      {"robot: {radius: 0}\nrobots: [{name: r}]\n", "robot.radius"},
      {"colour: red\nrobots: [{name: r}]\n", "colour"},
  };
  for (const BadCase& bc : cases) {
    const std::string e = errorOf(bc.yaml);
    EXPECT_NE(e.find(std::string("'") + bc.key), std::string::npos) << bc.yaml << "\n-> " << e;
    EXPECT_EQ(e.rfind("t.yaml", 0), 0u) << "error does not start with the source: " << e;
  }
}

TEST(FleetConfig, SyntaxErrorsGiveTheLine) {
  const std::string e = errorOf("robots:\n  - name: [unclosed\n");
  EXPECT_NE(e.find("t.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax"), std::string::npos) << e;
}

TEST(FleetConfig, ThreadBoundCountsThePoolNotTheRobots) {
  std::string yaml = "threads: {planner_workers: 2, max_threads: 6}\nrobots:\n";
  for (int i = 0; i < 16; ++i) yaml += "  - {name: robot" + std::to_string(i + 1) + "}\n";
  auto c = parseConfig(yaml, "t.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;  // 2 planners + 4 <= 6
  auto bad = parseConfig("threads: {max_threads: 19}\n" + yaml.substr(yaml.find("robots")), "t.yaml");
  ASSERT_FALSE(bad.ok());  // 16 planners + 4 > 19
  EXPECT_NE(bad.error().message.find("threads.max_threads"), std::string::npos);
}

TEST(FleetConfig, ShippedConfigsLoad) {
  for (const char* f : {"/config/central.yaml", "/config/examples/central-independent-pool.yaml"}) {
    auto c = loadConfig(std::string(PECMAN_SOURCE_DIR) + f);
    EXPECT_TRUE(c.ok()) << f << ": " << c.error().message;
  }
  auto missing = loadConfig("/nonexistent/central.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace pecman::fleet
