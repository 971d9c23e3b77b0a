// pecman-central with 3 robots on a small world reaches every goal.
// The real server runs as its own process; an in-test FakeWorld plays the
// robots (poses, SLAM-style maps revealed as they move, perfect path
// following). The robots' SLAM frames are rotated and moved against the
// world (T_i), the walls are unknown at start, and a wall stands between
// every robot and its goal, so success needs: map ingest through T_i, wall
// deltas to the planners, plans back in each robot's frame, and repairs.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "shared/core/walls_io.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/header.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/fleet/central_process.hpp"
#include "tests/integration/fleet/fake_world.hpp"

namespace pecman::fleet_testing {
namespace {

using namespace std::chrono_literals;

struct Case {
  FakeRobot robot;
  core::Vec2 goal;
};

std::string configYaml(std::uint32_t domain, const std::vector<Case>& cases, const char* mode) {
  std::ostringstream y;
  y.precision(17);
  y << "dds: {domain_id: " << domain << "}\n"
    << "planning: {bounds: [0, 0, 20, 20], mode: " << mode << ", goal_tolerance: 0.5,"
    << " planner: {iterations: 3000}}\n"
    << "robot: {radius: 0.4, max_speed: 1.0}\n"
    << "planning_extra: null\n";
  std::string s = y.str();
  s.erase(s.find("planning_extra"));  // (keeps the stream code simple)
  std::ostringstream r;
  r.precision(17);
  r << "robots:\n";
  for (const Case& c : cases) {
    r << "  - {name: " << c.robot.name << ", transform: {x: " << c.robot.transform.x << ", y: " << c.robot.transform.y
      << ", yaw: " << c.robot.transform.yaw << "}, goal: [" << c.goal.x() << ", " << c.goal.y() << "]}\n";
  }
  return s + r.str();
}

// The fake world's true walls, a test domain and a participant on it.
struct Bus {
  std::optional<core::WallMap> truth;
  std::optional<std::uint32_t> domain;
  std::optional<dds::Participant> pp;
};

void join(Bus& b) {
  auto truth = core::loadWallsFile(std::string(PECMAN_SOURCE_DIR) + "/tests/integration/fleet/data/fake_world.walls");
  ASSERT_TRUE(truth.ok()) << truth.error().message;
  b.truth.emplace(std::move(*truth));
  auto domain = dds::testing::testDomainId();
  ASSERT_TRUE(domain.ok());
  b.domain = *domain;
  auto opts = dds::testing::testParticipantOptions();
  ASSERT_TRUE(opts.ok());
  auto pp = dds::Participant::create(*opts);
  ASSERT_TRUE(pp.ok()) << pp.error().message;
  b.pp.emplace(std::move(*pp));
}

void runFleet(const char* mode) {
  const std::vector<Case> cases = {
      {{"robot1", core::Pose2{3.0, 3.0, 0.0}, core::Vec2(3, 3)}, core::Vec2(16, 3)},
      {{"robot2", core::Pose2{17.0, 17.0, M_PI / 2}, core::Vec2(17, 17)}, core::Vec2(3, 16)},
      {{"robot3", core::Pose2{-4.0, 12.0, -2.5}, core::Vec2(3, 10)}, core::Vec2(17, 10)},
  };
  Bus bus;
  ASSERT_NO_FATAL_FAILURE(join(bus));
  auto& truth = bus.truth;
  auto& domain = bus.domain;
  auto& pp = bus.pp;
  std::vector<FakeRobot> robots;
  for (const Case& c : cases) robots.push_back(c.robot);
  auto world = FakeWorld::create(*pp, *truth, robots, FakeWorldOptions{});
  ASSERT_TRUE(world.ok()) << world.error().message;

  // The coordination commands robot1 gets (King / follow / flee / ...).
  auto coord = dds::Reader<msg::idl::CoordCommand>::create(*pp, "/robot1/coord", dds::qos::coordCommand());
  ASSERT_TRUE(coord.ok()) << coord.error().message;
  std::size_t commands = 0, bad_frames = 0;
  int max_king = -1;
  auto takeCommands = [&] {
    (void)coord->take([&](const msg::idl::CoordCommand& m, const dds::SampleInfo&) {
      auto c = msg::fromDds(m);
      if (!c) return;
      ++commands;
      bad_frames += c->header.frame_id == "robot1/map" && c->value.robot == "robot1" ? 0 : 1;
      max_king = std::max(max_king, static_cast<int>(c->value.command.king));
    });
  };
  CentralProcess central(configYaml(*domain, cases, mode));
  ASSERT_TRUE(central.started());
  (*world)->start();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<bool> reached(cases.size(), false);
  std::size_t n_reached = 0;
  while (n_reached < cases.size() && std::chrono::steady_clock::now() - t0 < 150s) {
    std::this_thread::sleep_for(200ms);
    takeCommands();
    ASSERT_TRUE(central.running()) << "pecman-central exited";
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (!reached[i] && core::dist((*world)->position(i), cases[i].goal) < 0.6) {
        reached[i] = true;
        ++n_reached;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%s reached its goal after %.1f s\n", cases[i].robot.name.c_str(), s);
      }
    }
  }
  (*world)->stop();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const core::Vec2 p = (*world)->position(i);
    EXPECT_TRUE(reached[i]) << cases[i].robot.name << " at (" << p.x() << ", " << p.y() << "), goal ("
                            << cases[i].goal.x() << ", " << cases[i].goal.y() << "), plans received "
                            << (*world)->plansReceived(i);
  }
  EXPECT_EQ((*world)->wallCrossings(), 0) << "a robot following its plan went through a wall";
  EXPECT_GT(commands, 20u) << "too few /robot1/coord commands";
  EXPECT_EQ(bad_frames, 0u);
  EXPECT_GE(max_king, 0) << "no King was ever crowned";
  EXPECT_LT(max_king, static_cast<int>(cases.size()));
  EXPECT_EQ(central.stop(), 0) << "pecman-central did not exit cleanly";
}

TEST(FleetGoals, ThreeRobotsReachTheirGoalsShared) { runFleet("shared"); }

// pecman-central --state: a goal sent over /robot1/goal_pose survives a
// restart. The restarted server's first plans already lead to it, not to
// the config's goal (without the state file they do: the test fails).
TEST(FleetGoals, ARestartedCentralResumesTheAcceptedGoal) {
  const core::Vec2 config_goal(16, 3), sent_goal(3, 16);
  const std::vector<Case> cases = {{{"robot1", core::Pose2{0.0, 0.0, 0.0}, core::Vec2(3, 3)}, config_goal}};
  Bus bus;
  ASSERT_NO_FATAL_FAILURE(join(bus));
  auto& truth = bus.truth;
  auto& domain = bus.domain;
  auto& pp = bus.pp;
  FakeWorldOptions wo;
  wo.speed = 0.0;  // the robot stays at its start: only the plan's end matters
  auto world = FakeWorld::create(*pp, *truth, {cases[0].robot}, wo);
  ASSERT_TRUE(world.ok()) << world.error().message;
  auto goal = dds::Writer<msg::idl::PoseStamped>::create(*pp, "/robot1/goal_pose", dds::qos::defaults());
  ASSERT_TRUE(goal.ok()) << goal.error().message;
  char dir[] = "/tmp/pecman-goal-state-it-XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string state = std::string(dir) + "/goals.yaml";
  const auto endsAt = [&](const core::Vec2& g) {
    const std::vector<core::Vec2> p = (*world)->plan(0);
    return !p.empty() && core::dist(p.back(), g) < 0.5;
  };
  const auto waitFor = [&](auto&& done, std::chrono::seconds limit) {
    const auto t0 = std::chrono::steady_clock::now();
    while (!done() && std::chrono::steady_clock::now() - t0 < limit) std::this_thread::sleep_for(50ms);
    return done();
  };
  (*world)->start();
  {
    CentralProcess central(configYaml(*domain, cases, "shared"), "info", {"--state", state});
    ASSERT_TRUE(central.started());
    ASSERT_TRUE(waitFor([&] { return endsAt(config_goal); }, 30s)) << "no plan to the config's goal";
    // Re-sent until the plan leads there (the writer may not be matched yet).
    ASSERT_TRUE(waitFor(
        [&] {
          auto m = msg::toPoseStampedMsg(core::Pose2{sent_goal.x(), sent_goal.y(), 0.0},
                                         msg::Header{msg::RosTime{}, "map"});
          if (m) (void)goal->write(*m);
          std::this_thread::sleep_for(200ms);
          return endsAt(sent_goal);
        },
        30s))
        << "the sent goal was not planned to";
    EXPECT_EQ(central.stop(), 0);
  }
  std::ostringstream file;
  file << std::ifstream(state).rdbuf();
  const std::string text = file.str();
  EXPECT_NE(text.find("robot1: [3, 16]"), std::string::npos) << text;
  const std::uint64_t before = (*world)->plansReceived(0);
  CentralProcess again(configYaml(*domain, cases, "shared"), "info", {"--state", state});
  ASSERT_TRUE(again.started());
  ASSERT_TRUE(waitFor([&] { return (*world)->plansReceived(0) > before && !(*world)->plan(0).empty(); }, 30s))
      << "no plan from the restarted server";
  EXPECT_TRUE(endsAt(sent_goal)) << "the restarted server's first plan does not lead to the sent goal";
  std::this_thread::sleep_for(1s);
  EXPECT_TRUE(endsAt(sent_goal)) << "the restarted server went back to the config's goal";
  EXPECT_EQ(again.stop(), 0);
  (*world)->stop();
  std::remove(state.c_str());
  rmdir(dir);
}
TEST(FleetGoals, ThreeRobotsReachTheirGoalsIndependent) { runFleet("independent"); }

// A robot that makes no progress towards its goal is reported stuck
// (issue 20 item 3): here the fake robot never moves (speed 0) although it
// has a plan; with timeouts.stuck_s 1.5 the server logs one episode, names
// the goal, the position and the plan, and counts it at exit.
TEST(FleetGoals, ARobotWithoutProgressIsLoggedStuck) {
  const std::vector<Case> cases = {{{"robot1", core::Pose2{0.0, 0.0, 0.0}, core::Vec2(3, 3)}, core::Vec2(16, 3)}};
  Bus bus;
  ASSERT_NO_FATAL_FAILURE(join(bus));
  FakeWorldOptions wo;
  wo.speed = 0.0;
  auto world = FakeWorld::create(*bus.pp, *bus.truth, {cases[0].robot}, wo);
  ASSERT_TRUE(world.ok()) << world.error().message;
  (*world)->start();
  CentralProcess central(configYaml(*bus.domain, cases, "shared") + "timeouts: {stuck_s: 1.5}\n", "info", {}, true);
  ASSERT_TRUE(central.started());
  const auto t0 = std::chrono::steady_clock::now();
  while ((*world)->plan(0).empty() && std::chrono::steady_clock::now() - t0 < 30s) std::this_thread::sleep_for(50ms);
  ASSERT_FALSE((*world)->plan(0).empty()) << "no plan";
  std::this_thread::sleep_for(4s);
  EXPECT_EQ(central.stop(), 0);
  (*world)->stop();
  const std::string& out = central.output();
  const auto first = out.find("robot1: stuck: no progress towards its goal (16.00, 3.00) for 1 s, at (3.00, 3.00); a plan of");
  EXPECT_NE(first, std::string::npos) << out;
  EXPECT_EQ(out.find("robot1: stuck:", first + 1), std::string::npos) << "reported more than once";
  EXPECT_NE(out.find("stuck episodes 1"), std::string::npos) << out;
}

}  // namespace
}  // namespace pecman::fleet_testing
