// buildWorld: walls sources, automatic and explicit starts, start checks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "tools/world/world_builder.hpp"

namespace pecman::world {
namespace {

std::string writeBox() {
  const std::string path = ::testing::TempDir() + "/world_builder_box.walls";
  std::ofstream(path) << "bounds 10 10\n0 0 10 0\n10 0 10 10\n10 10 0 10\n0 10 0 0\n5 0 5 4\n";
  return path;
}

WorldConfig boxConfig() {
  WorldConfig c;
  c.source = "test.yaml";
  c.world.walls_file = writeBox();
  RobotParams a;
  a.name = "robot1";
  a.start = core::Pose2{2.0, 2.0, 0.0};
  RobotParams b;
  b.name = "robot2";
  b.start = core::Pose2{8.0, 2.0, 1.0};
  b.goal = core::Vec2(8.0, 8.0);
  c.robots = {a, b};
  return c;
}

TEST(WorldBuilder, WallsFileWithExplicitStarts) {
  const auto w = buildWorld(boxConfig());
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->walls.size(), 5u);
  ASSERT_EQ(w->starts.size(), 2u);
  EXPECT_DOUBLE_EQ(w->starts[1].yaw, 1.0);
  EXPECT_FALSE(w->goals[0].has_value());
  ASSERT_TRUE(w->goals[1].has_value());
  EXPECT_DOUBLE_EQ(w->goals[1]->y(), 8.0);
}

// Automatic starts and goals keep world.start_clearance from every wall
// (pecman-demo sets the central planner's clearance: a patrol sends robots
// back to their starts, and central refused starts 0.55 m from a wall as
// goals, so an 8-robot soak stood still after the first leg).
TEST(WorldBuilder, AutomaticStartsAndGoalsKeepTheStartClearance) {
  for (const double keep : {0.0, 0.9}) {
    SCOPED_TRACE(keep);
    WorldConfig c = boxConfig();
    for (RobotParams& r : c.robots) {
      r.start.reset();
      r.goal.reset();
    }
    c.world.start_clearance = keep;
    const auto w = buildWorld(c);
    ASSERT_TRUE(w.ok()) << w.error().message;
    double nearest = 1e9;
    for (std::size_t i = 0; i < w->starts.size(); ++i) {
      nearest = std::min(nearest, w->walls.nearestWallDistance(w->starts[i].position(), 10.0));
      ASSERT_TRUE(w->goals[i].has_value());
      nearest = std::min(nearest, w->walls.nearestWallDistance(*w->goals[i], 10.0));
    }
    EXPECT_GE(nearest, std::max(keep, c.robots[0].radius));
  }
}

TEST(WorldBuilder, ScenarioGivesCrossModeStartsFacingTheGoals) {
  WorldConfig c;
  c.source = "test.yaml";
  c.world.scenario = "building";
  c.world.seed = 3;
  for (int i = 1; i <= 3; ++i) {
    RobotParams r;
    r.name = "robot" + std::to_string(i);
    c.robots.push_back(r);
  }
  const auto w = buildWorld(c);
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->walls.size(), 41u);  // Table I: building has 41 walls
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(w->goals[i].has_value());
    const core::Vec2 d = *w->goals[i] - w->starts[i].position();
    EXPECT_NEAR(w->starts[i].yaw, std::atan2(d.y(), d.x()), 1e-12);
    EXPECT_GT(d.norm(), 10.0);
  }
  // Same seed, same world.
  const auto again = buildWorld(c);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->walls.walls()[7].a, w->walls.walls()[7].a);
}

TEST(WorldBuilder, StartInsideAWallIsAnErrorNamingTheRobot) {
  WorldConfig c = boxConfig();
  c.robots[1].start = core::Pose2{5.2, 2.0, 0.0};  // 0.2 m from the wall x = 5
  const auto w = buildWorld(c);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("robots[1].start (5.200, 2.000) lies in or within the robot radius of a wall"),
            std::string::npos)
      << w.error().message;
}

TEST(WorldBuilder, OverlappingStartsAndOutsideStartsAreErrors) {
  WorldConfig c = boxConfig();
  c.robots[1].start = core::Pose2{2.5, 2.5, 0.0};
  auto w = buildWorld(c);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("robots[1].start (2.500, 2.500) overlaps robots[0] (robot1)"), std::string::npos)
      << w.error().message;
  c = boxConfig();
  c.robots[0].start = core::Pose2{-3.0, 2.0, 0.0};
  w = buildWorld(c);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("robots[0].start (-3.000, 2.000) is not inside the world bounds"),
            std::string::npos)
      << w.error().message;
}

// A 100 x 100-cell map at 0.1 m (10 x 10 m): the square of cells
// [free_from, free_to)^2 free, a ring one cell wide around it occupied, the
// rest `outside` (a PGM value: 0 occupied, 128 unknown). With everything
// else occupied the walls are the outlines of the occupied region.
std::string writeSolidMap(const std::string& name, int free_from, int free_to, int outside = 0) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream pgm(dir + "/" + name + ".pgm", std::ios::binary);
    pgm << "P5\n100 100\n255\n";
    for (int y = 0; y < 100; ++y) {
      for (int x = 0; x < 100; ++x) {
        const int row = 99 - y;  // PGM rows run top-down, map y bottom-up
        const auto in = [&](int lo, int hi) { return x >= lo && x < hi && row >= lo && row < hi; };
        pgm.put(static_cast<char>(in(free_from, free_to) ? 254 : in(free_from - 1, free_to + 1) ? 0 : outside));
      }
    }
  }
  const std::string yaml = dir + "/" + name + ".yaml";
  std::ofstream(yaml) << "image: " << name << ".pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"
                      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml;
}

// Two robots without starts (automatic), source test.yaml.
WorldConfig twoRobots() {
  WorldConfig c;
  c.source = "test.yaml";
  for (int i = 1; i <= 2; ++i) {
    RobotParams r;
    r.name = "robot" + std::to_string(i);
    c.robots.push_back(r);
  }
  return c;
}

// Every start inside writeSolidMap's free room of cells [10, 50) (1..5 m).
void expectStartsInTheRoom(const BuiltWorld& w) {
  for (const core::Pose2& p : w.starts) {
    EXPECT_GT(p.x, 1.0);
    EXPECT_LT(p.x, 5.0);
    EXPECT_GT(p.y, 1.0);
    EXPECT_LT(p.y, 5.0);
  }
}

TEST(WorldBuilder, NoRobotStartsInsideTheSolidOfAMap) {
  WorldConfig c = twoRobots();
  c.world.map_yaml = writeSolidMap("solid_all", 0, 0);  // every cell occupied
  const auto none = buildWorld(c);
  EXPECT_FALSE(none.ok()) << "robots were placed in an all-occupied map";
  c.world.map_yaml = writeSolidMap("solid_room", 10, 50);  // a free 4 x 4 m room
  const auto w = buildWorld(c);
  ASSERT_TRUE(w.ok()) << w.error().message;
  expectStartsInTheRoom(*w);
  // An explicit start in the solid (clear of every outline) is refused too.
  c.robots[0].start = core::Pose2{7.5, 7.5, 0.0};
  c.robots[1].start = core::Pose2{3.0, 3.0, 0.0};
  const auto inside = buildWorld(c);
  ASSERT_FALSE(inside.ok());
  EXPECT_NE(inside.error().message.find("robots[0].start"), std::string::npos) << inside.error().message;
  EXPECT_NE(inside.error().message.find("occupied cell"), std::string::npos) << inside.error().message;
}

// A SLAM map's unknown exterior is no place for automatic starts or
// pedestrians: before, it was the largest free region (84 of 100 m^2 here).
TEST(WorldBuilder, AutomaticStartsAndPedestriansStayInAMapsKnownFreeCells) {
  WorldConfig c = twoRobots();
  c.world.map_yaml = writeSolidMap("unknown_around", 10, 50, 128);  // a free 4 x 4 m room in unknown
  const auto w = buildWorld(c);
  ASSERT_TRUE(w.ok()) << w.error().message;
  expectStartsInTheRoom(*w);
  ASSERT_TRUE(w->walkable);
  EXPECT_TRUE(w->walkable(core::Vec2(3, 3)));
  EXPECT_FALSE(w->walkable(core::Vec2(8, 8)));  // unknown
  EXPECT_FALSE(w->walkable(core::Vec2(0.95, 3)));  // the occupied ring
}

TEST(WorldBuilder, MissingWallsFileIsAnErrorNamingTheKey) {
  WorldConfig c = boxConfig();
  c.world.walls_file = "/nonexistent/x.walls";
  const auto w = buildWorld(c);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("world.walls"), std::string::npos) << w.error().message;
  EXPECT_NE(w.error().message.find("/nonexistent/x.walls"), std::string::npos) << w.error().message;
}

}  // namespace
}  // namespace pecman::world
