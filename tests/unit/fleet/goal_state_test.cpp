// The goal state file (central/fleet/goal_state.hpp): what a restarted
// pecman-central resumes with.
#include "central/fleet/goal_state.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace pecman::fleet {
namespace {

FleetConfig twoRobots() {
  auto c = parseConfig("robots:\n  - {name: robot1, goal: [1, 2]}\n  - {name: robot2}\n", "test.yaml");
  EXPECT_TRUE(c.ok()) << c.error().message;
  return *c;
}

std::string tempDir() {
  char dir[] = "/tmp/pecman-goal-state-XXXXXX";
  EXPECT_NE(mkdtemp(dir), nullptr);
  return dir;
}

TEST(GoalState, WrittenGoalsReadBackExactly) {
  const FleetConfig c = twoRobots();
  const std::vector<std::optional<core::Vec2>> goals = {core::Vec2(0.1, -3.3333333333333335), std::nullopt};
  const std::string text = formatGoalState(goals, c);
  EXPECT_NE(text.find("robot1: [0.10000000000000001, -3.3333333333333335]"), std::string::npos) << text;
  EXPECT_EQ(text.find("robot2"), std::string::npos) << text;
  auto back = parseGoalState(text, "state", c);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_TRUE((*back)[0].has_value());
  EXPECT_EQ((*back)[0]->x(), 0.1);
  EXPECT_EQ((*back)[0]->y(), -3.3333333333333335);
  EXPECT_FALSE((*back)[1].has_value());
  auto none = parseGoalState(formatGoalState({std::nullopt, std::nullopt}, c), "state", c);
  ASSERT_TRUE(none.ok()) << none.error().message;
  EXPECT_FALSE((*none)[0] || (*none)[1]);
}

TEST(GoalState, BadFilesAreRefusedWithTheLine) {
  const FleetConfig c = twoRobots();
  const struct {
    const char* text;
    const char* message;
  } bad[] = {
      {"goals:\n  robot9: [1, 2]\n", "state:2: robot 'robot9' is not in the config"},
      {"goals:\n  robot1: [1]\n", "state:2: robot1: expected [x, y] (finite numbers)"},
      {"goals:\n  robot1: [1, .nan]\n", "state:2: robot1: expected [x, y] (finite numbers)"},
      {"goals:\n  robot1: [1, 2]\n  robot1: [3, 4]\n", "robot1"},
      {"goals: [1, 2]\n", "state: expected a mapping 'goals: {robot: [x, y], ...}'"},
      {"", "state: expected a mapping"},
  };
  for (const auto& b : bad) {
    auto r = parseGoalState(b.text, "state", c);
    ASSERT_FALSE(r.ok()) << b.text;
    EXPECT_NE(r.error().message.find(b.message), std::string::npos) << b.text << " -> " << r.error().message;
  }
}

TEST(GoalState, ApplyReplacesTheConfigGoalsAndNeverStopsAStart) {
  const std::string dir = tempDir();
  const std::string path = dir + "/goals.yaml";
  FleetConfig c = twoRobots();
  std::string warning;
  EXPECT_EQ(applyGoalState(path, c, &warning), 0);  // first start: no file
  EXPECT_EQ(warning, "");
  ASSERT_TRUE(c.robots[0].goal.has_value());
  EXPECT_EQ(c.robots[0].goal->x(), 1.0);

  GoalStateFile file(path);
  ASSERT_TRUE(file.save({std::nullopt, core::Vec2(7.5, 8.0)}, c).ok());
  EXPECT_NE(access((path + ".tmp").c_str(), F_OK), 0) << "the temporary file is renamed over the state";
  EXPECT_EQ(applyGoalState(path, c, &warning), 1);
  EXPECT_EQ(warning, "");
  EXPECT_EQ(c.robots[0].goal->x(), 1.0);  // not in the file: the config's
  ASSERT_TRUE(c.robots[1].goal.has_value());
  EXPECT_EQ(c.robots[1].goal->x(), 7.5);

  std::ofstream(path) << "goals: {robot1: [oops]}\n";
  FleetConfig d = twoRobots();
  EXPECT_EQ(applyGoalState(path, d, &warning), 0);
  EXPECT_NE(warning.find("expected [x, y]"), std::string::npos) << warning;
  EXPECT_NE(warning.find("starting from the config's goals"), std::string::npos) << warning;
  EXPECT_EQ(d.robots[0].goal->x(), 1.0);

  warning.clear();
  EXPECT_EQ(applyGoalState(dir, d, &warning), 0);  // a directory: refused, not read
  EXPECT_NE(warning.find("directory"), std::string::npos) << warning;

  GoalStateFile nowhere(dir + "/no/such/dir/goals.yaml");
  auto s = nowhere.save({core::Vec2(1, 1), std::nullopt}, c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("cannot write"), std::string::npos) << s.error().message;
  std::remove(path.c_str());
  rmdir(dir.c_str());
}

}  // namespace
}  // namespace pecman::fleet
