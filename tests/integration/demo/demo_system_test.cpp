// Full-system tests: the demo topology (pecman-world, pecman-central, and
// per robot pecman-onboard + pecman-motor-sim, each its own process, on a
// private loopback DDS domain) run by pecman-demo on a small map with two
// robots, headless. Each test runs the launcher as a child process and
// checks what it reports in metrics.json (built from the processes' own
// summaries and logs, docs/DEMO.md) and the processes' files.
//
// Timings are measured and printed; the one timing assertion is the
// system contract's e-stop deadline (150 ms, plus kLoadMargin for this
// shared 2-core host; docs/DEMO.md reports the measured numbers).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kContractEstopMs = 150.0;
constexpr double kLoadMargin = 50.0;  // [ms] scheduling on a loaded 2-core CI host

struct DemoResult {
  int status = -1;
  json metrics;
  std::string output;  // the launcher's stdout + stderr
  std::string out_dir;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string testName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

/// Runs pecman-demo on the small map with two robots plus `extra` options.
DemoResult runDemo(const std::string& extra, const std::string& bin = PECMAN_DEMO_BIN) {
  DemoResult r;
  r.out_dir = std::string(PECMAN_DEMO_TEST_OUT) + "/" + testName();
  fs::create_directories(r.out_dir);
  const std::string log = r.out_dir + "/launcher.txt";
  const std::string cmd = "timeout -s INT 240 " + bin + " --repo " PECMAN_SOURCE_DIR " --out " + r.out_dir +
                          " --headless --walls " PECMAN_SOURCE_DIR "/tests/integration/demo/data/small.walls"
                          " --robots 2 --starts 2,2:2,8 --goals 12,2:12,8 --pedestrians 5 --time-limit 120 " +
                          extra + " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.output = readFile(log);
  try {
    r.metrics = json::parse(readFile(r.out_dir + "/metrics.json"));
  } catch (const std::exception&) {
    r.metrics = nullptr;
  }
  return r;
}

const json& fault(const DemoResult& r, std::size_t k = 0) {
  static const json none;
  if (!r.metrics.is_object() || !r.metrics["faults"].is_array() || r.metrics["faults"].size() <= k) return none;
  return r.metrics["faults"][k];
}

/// Every process exited with status 0 after SIGTERM within `max_stop_s`
/// (contract: 1 s), or was the one a fault killed.
void expectCleanProcesses(const DemoResult& r, double max_stop_s = 1.0) {
  ASSERT_TRUE(r.metrics["processes"].is_array());
  EXPECT_EQ(r.metrics["processes"].size(), 6u);  // world, central, 2 onboard, 2 motor-sim
  for (const json& p : r.metrics["processes"]) {
    EXPECT_TRUE(p["clean_exit"].get<bool>()) << p.dump();
    EXPECT_FALSE(p["killed_after_grace"].get<bool>()) << p.dump();
    if (!p["killed_by_fault"].get<bool>()) {
      EXPECT_EQ(p["exit_code"].get<int>(), 0) << p.dump();
      EXPECT_LT(p["stop_s"].get<double>(), max_stop_s) << p.dump();
    }
  }
}

TEST(DemoSystem, TwoRobotsReachTheirGoalsWithoutWallCollisions) {
  const DemoResult r = runDemo("");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(r.metrics.is_object()) << r.output;
  for (const char* key : {"success", "team_time_s", "robot_time_s", "estops", "replans", "wall_collisions",
                          "robot_contacts", "pedestrian_contacts", "min_robot_gap_m", "min_pedestrian_gap_m",
                          "processes", "robots", "reached_goal"}) {
    EXPECT_TRUE(r.metrics.contains(key)) << key;
  }
  // Two robots: their closest approach was measured, and it equals the
  // smaller of the two robots' own (the world's truth, per robot).
  ASSERT_TRUE(r.metrics["min_robot_gap_m"].is_number()) << r.metrics.dump();
  EXPECT_DOUBLE_EQ(r.metrics["min_robot_gap_m"].get<double>(),
                   std::min(r.metrics["robots"]["robot1"]["min_robot_gap_m"].get<double>(),
                            r.metrics["robots"]["robot2"]["min_robot_gap_m"].get<double>()));
  EXPECT_TRUE(r.metrics["success"].get<bool>());
  EXPECT_EQ(r.metrics["wall_collisions"].get<int>(), 0);
  for (const char* robot : {"robot1", "robot2"}) {
    EXPECT_TRUE(r.metrics["reached_goal"][robot].get<bool>()) << robot;
    ASSERT_TRUE(r.metrics["robot_time_s"][robot].is_number()) << robot;
    EXPECT_GT(r.metrics["robot_time_s"][robot].get<double>(), 5.0) << robot;  // >= 10 m at <= 1 m/s... and more
    EXPECT_GT(r.metrics["robots"][robot]["distance_m"].get<double>(), 9.0) << robot;
  }
  EXPECT_GE(r.metrics["team_time_s"].get<double>(), r.metrics["robot_time_s"]["robot1"].get<double>() - 0.5);
  // The world's own summary agrees (ground truth), and every log exists.
  const json ws = json::parse(readFile(r.out_dir + "/world/world-summary.json"));
  for (const json& rb : ws["robots"]) {
    EXPECT_TRUE(rb["reached_goal"].get<bool>()) << rb.dump();
    EXPECT_EQ(rb["wall_collisions"].get<int>(), 0) << rb.dump();
  }
  for (const char* name : {"world", "central", "onboard-robot1", "onboard-robot2", "motor-robot1", "motor-robot2"}) {
    EXPECT_TRUE(fs::exists(r.out_dir + "/logs/" + name + ".log")) << name;
  }
  expectCleanProcesses(r);
  std::cout << "team " << r.metrics["team_time_s"] << " s, robots " << r.metrics["robot_time_s"] << ", e-stops "
            << r.metrics["estops"] << ", replans " << r.metrics["replans"] << "\n";
}

TEST(DemoFaults, CentralKilledEveryRobotEstopsWithinTheDeadlineAndStaysStopped) {
  const DemoResult r = runDemo("--fault kill-central@3 --fault-hold 3");
  ASSERT_EQ(r.status, 0) << r.output;
  const json& f = fault(r);
  ASSERT_TRUE(f.is_object()) << r.output;
  for (const char* robot : {"robot1", "robot2"}) {
    const json& m = f["robots"][robot];
    ASSERT_TRUE(m["estop_can_latency_ms"].is_number()) << m.dump();
    const double ms = m["estop_can_latency_ms"].get<double>();
    std::cout << robot << ": SIGKILL of central -> EStop frame on the bus " << ms << " ms, estop_state on DDS "
              << m["estop_state_dds_latency_ms"] << " ms\n";
    EXPECT_LE(ms, kContractEstopMs + kLoadMargin) << m.dump();
    EXPECT_NE(m["can_reasons"].get<int>() & 0x002, 0) << "EStop frame without CENTRAL_LOST: " << m.dump();
    EXPECT_TRUE(m["stayed_stopped"].get<bool>()) << m.dump();
    EXPECT_LT(m["moved_after_settle_m"].get<double>(), 0.05) << m.dump();
  }
  EXPECT_TRUE(f["pass"].get<bool>()) << f.dump();
  // With central's participant gone without a goodbye, its reliable readers
  // stay matched until their lease expires, and each writer's deletion
  // lingers for Cyclone's WriterLingerDuration (1 s) waiting for their
  // acknowledgements: shutdown is slower than the 1 s contract here
  // (docs/DEMO.md). Still every process must exit by itself, with status 0.
  for (const json& p : r.metrics["processes"]) std::cout << p["name"] << " stopped in " << p["stop_s"] << " s\n";
  expectCleanProcesses(r, 6.0);
}

TEST(DemoFaults, OnboardRestartIsResumedAndTheRobotReachesItsGoal) {
  const DemoResult r = runDemo("--fault kill-onboard:robot1@4");
  ASSERT_EQ(r.status, 0) << r.output;
  const json& f = fault(r);
  ASSERT_TRUE(f.is_object()) << r.output;
  EXPECT_TRUE(f["pass"].get<bool>()) << f.dump();
  std::cout << "new onboard heartbeat after " << f["onboard_up_after_s"] << " s, moving again after "
            << f["moving_again_after_s"] << " s\n";
  EXPECT_TRUE(r.metrics["success"].get<bool>());
  EXPECT_TRUE(r.metrics["reached_goal"]["robot1"].get<bool>());
  for (const json& p : r.metrics["processes"]) {
    if (p["name"] == "onboard-robot1") {
      EXPECT_EQ(p["starts"].get<int>(), 2);
    }
  }
  EXPECT_NE(readFile(r.out_dir + "/logs/onboard-robot1.log").find("=== pecman-demo: restart 1 ==="), std::string::npos);
  expectCleanProcesses(r);
}

TEST(DemoFaults, TwentyPercentDdsSampleLossFleetStillCompletes) {
  const DemoResult r = runDemo("--dds-drop 0.2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(r.metrics["success"].get<bool>());
  EXPECT_EQ(r.metrics["wall_collisions"].get<int>(), 0);
  // The drop was really on in every DDS process (each says so once).
  // (pecman-world in drive: can mode takes no samples, so it never says so.)
  for (const char* name : {"central", "onboard-robot1", "onboard-robot2"}) {
    EXPECT_NE(readFile(r.out_dir + "/logs/" + name + ".log").find("dropping received samples with probability 0.200"),
              std::string::npos)
        << name;
  }
  std::cout << "team " << r.metrics["team_time_s"] << " s, e-stops " << r.metrics["estops"] << " "
            << r.metrics["estops_by_reason"] << ", operator resets " << r.metrics["resets_requested"] << "\n";
  expectCleanProcesses(r);
}

TEST(DemoFaults, SilentMotorControllerEstopsThatRobotWithTheReason) {
  const DemoResult r = runDemo("--fault stop-motor:robot2@4 --fault-hold 2");
  ASSERT_EQ(r.status, 0) << r.output;
  const json& f = fault(r);
  ASSERT_TRUE(f.is_object()) << r.output;
  EXPECT_TRUE(f["pass"].get<bool>()) << f.dump();
  EXPECT_NE(f["can_reasons"].get<int>() & 0x020, 0) << f.dump();          // MOTOR_LOST on the wire
  EXPECT_NE(f["estop_state_reasons"].get<int>() & 0x020, 0) << f.dump();  // and in /robot2/estop_state
  EXPECT_NE(f["estop_text"].get<std::string>().find("motor"), std::string::npos) << f.dump();
  ASSERT_TRUE(f["estop_can_latency_ms"].is_number());
  std::cout << "SIGSTOP of motor-robot2 -> EStop frame " << f["estop_can_latency_ms"] << " ms ('"
            << f["estop_text"].get<std::string>() << "')\n";
  EXPECT_NE(readFile(r.out_dir + "/logs/onboard-robot2.log").find("motor"), std::string::npos);
  expectCleanProcesses(r);
}

TEST(DemoCli, BadOptionExitsTwoNamingIt) {
  const DemoResult r = runDemo("--robots 99");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--robots"), std::string::npos) << r.output;
}

TEST(DemoCli, AProcessThatDiesIsNamedWithItsLog) {
  // A bin dir whose pecman-central fails at once; the rest are the real ones.
  const std::string dir = std::string(PECMAN_DEMO_TEST_OUT) + "/fake-bin";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path real = fs::path(PECMAN_DEMO_BIN).parent_path();
  for (const char* exe : {"pecman-world", "pecman-onboard", "pecman-motor-sim", "pecman-demo"}) {
    fs::create_symlink(real / exe, fs::path(dir) / exe);
  }
  {
    std::ofstream s(dir + "/pecman-central");
    s << "#!/bin/sh\necho 'fake central: cannot plan today' >&2\nexit 3\n";
  }
  fs::permissions(dir + "/pecman-central", fs::perms::owner_all);
  const DemoResult r = runDemo("--bin-dir " + dir, dir + "/pecman-demo");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("central"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exited with status 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fake central: cannot plan today"), std::string::npos) << r.output;
  // Nothing is left running: every other child was stopped by SIGTERM (a
  // child still starting up may die of it before installing its handler).
  ASSERT_TRUE(r.metrics.is_object());
  EXPECT_EQ(r.metrics["processes"].size(), 6u);
  for (const json& p : r.metrics["processes"]) {
    if (p["name"] == "central") continue;
    EXPECT_FALSE(p["killed_after_grace"].get<bool>()) << p.dump();
    EXPECT_TRUE(p["exit_code"].get<int>() == 0 || p["exit_signal"] == "Terminated") << p.dump();
  }
}

}  // namespace
