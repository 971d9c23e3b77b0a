// `pecman-sim run`'s world options: one agent per --start/--goal pair, no two
// robots on one spot, reachability with the planner's own clearance, and no
// robot placed inside the solid of a map.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tools/sim/world_options.hpp"

namespace pecman::tools {
namespace {

namespace fs = std::filesystem;

class WorldOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pecman_world_options_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Parses `pecman-sim run ARGS...` (options only).
  static WorldOptions parse(std::vector<std::string> args) {
    args.insert(args.begin(), {"pecman-sim", "run"});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    CliArgs a(static_cast<int>(argv.size()), argv.data(), 2);
    return parseWorldOptions(a);
  }
  static std::string errorOf(const std::vector<std::string>& args) {
    try {
      parse(args);
    } catch (const CliError& e) {
      return e.what();
    }
    return "";
  }
  // A 10 x 6 m room split by a wall at x = 5 with a door of `door` metres
  // centred on y = 3.
  std::string doorWalls(double door) {
    const std::string path = (dir_ / "door.walls").string();
    std::ofstream f(path);
    f << "bounds 10 6\n5 0 5 " << 3.0 - door / 2 << "\n5 " << 3.0 + door / 2 << " 5 6\n";
    return path;
  }
  fs::path dir_;
};

TEST_F(WorldOptionsTest, StartsAndGoalsSetTheAgentCountAndMayNotOverlap) {
  const std::string walls = doorWalls(2.0);
  EXPECT_EQ(
      parse({"--walls", walls, "--seed", "1", "--start", "2,2/2,4", "--goal", "8,2/8,4"}).agents,
      2);
  EXPECT_EQ(parse({"--walls", walls, "--seed", "1", "--agents", "2", "--start", "2,2/2,4", "--goal",
                   "8,2/8,4"})
                .agents,
            2);
  std::string e = errorOf({"--walls", walls, "--seed", "1", "--agents", "3", "--start", "2,2/2,4",
                           "--goal", "8,2/8,4"});
  EXPECT_NE(e.find("--agents 3 but --start/--goal list 2 agents"), std::string::npos) << e;
  e = errorOf({"--walls", walls, "--seed", "1", "--start", "2,2/2.5,2", "--goal", "8,2/8,4"});
  EXPECT_NE(e.find("--start: agents 0 and 1 are 0.5"), std::string::npos) << e;
  e = errorOf({"--walls", walls, "--seed", "1", "--start", "2,2/2,4", "--goal", "8,3/8,3"});
  EXPECT_NE(e.find("--goal: agents 0 and 1"), std::string::npos) << e;
}

// The planner keeps SimConfig::plannerClearance() (0.55 m) from walls: a door
// wider than twice that is passable, a narrower one is not, whatever the grid.
TEST_F(WorldOptionsTest, ReachabilityUsesThePlannersClearance) {
  WorldOptions w;
  w.starts = {{2, 3}};
  w.goals = {{8, 3}};
  EXPECT_DOUBLE_EQ(w.config.plannerClearance(), 0.55);
  for (double door : {1.25, 1.3, 1.6}) {
    w.walls_file = doorWalls(door);
    EXPECT_NO_THROW(buildScenario(w)) << door << " m door";
  }
  for (double door : {0.9, 1.0, 1.05, 1.09}) {
    w.walls_file = doorWalls(door);
    try {
      buildScenario(w);
      ADD_FAILURE() << door << " m door passed";
    } catch (const CliError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot be reached"), std::string::npos) << e.what();
    }
  }
}

TEST_F(WorldOptionsTest, NoRobotIsPlacedInsideTheSolidOfAMap) {
  // 60 x 60 cells at 0.1 m; `free_from`..`free_to` (cells) a free square.
  auto writeMap = [&](int free_from, int free_to) {
    {
      std::ofstream pgm(dir_ / "m.pgm", std::ios::binary);
      pgm << "P5\n60 60\n255\n";
      for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 60; ++x) {
          const bool free = x >= free_from && x < free_to && y >= free_from && y < free_to;
          pgm.put(static_cast<char>(free ? 254 : 0));
        }
      }
    }
    std::ofstream(dir_ / "m.yaml") << "image: m.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"
                                      "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    return (dir_ / "m.yaml").string();
  };
  WorldOptions w;
  w.agents = 2;
  w.map_yaml = writeMap(0, 0);  // every cell occupied
  try {
    buildScenario(w);
    ADD_FAILURE() << "robots were placed in an all-occupied map";
  } catch (const CliError& e) {
    EXPECT_NE(std::string(e.what()).find("free space for a robot"), std::string::npos) << e.what();
  }
  w.map_yaml = writeMap(10, 50);  // a free 4 x 4 m room in the solid
  const sim::Scenario s = buildScenario(w);
  for (core::Vec2 p : s.starts) {
    EXPECT_GT(p.x(), 1.0);
    EXPECT_LT(p.x(), 5.0);
    EXPECT_GT(p.y(), 1.0);
    EXPECT_LT(p.y(), 5.0);
  }
}

}  // namespace
}  // namespace pecman::tools
