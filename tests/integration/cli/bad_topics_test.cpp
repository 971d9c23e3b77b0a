// Servers keep running on bad topics (docs/RELIABILITY.md "Bad input"): the
// real pecman-world (cmd_vel mode) and pecman-onboard processes on a private
// DDS domain get a barrage of invalid samples on every topic they subscribe
// to (NaN, inf, 1e300, unnormalisable quaternions, wrong frames, unknown
// enum values, plans over the path capacity). Each must stay up, keep
// publishing, still act on a good sample afterwards, and exit 0 on SIGTERM.
// (pecman-central: tests/integration/fleet/fleet_bad_input_test.cpp.)
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/qos.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/support/process.hpp"

namespace pecman {
namespace {

using pecman::test_support::slurp;
using pecman::test_support::spawnLogged;

namespace fs = std::filesystem;
using namespace std::chrono_literals;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool alive(pid_t pid) {
  int st = 0;
  return pid > 0 && ::waitpid(pid, &st, WNOHANG) == 0;
}

/// SIGTERM, then the exit status within `timeout` (-1: still running, killed).
int terminate(pid_t pid, std::chrono::seconds timeout = 5s) {
  ::kill(pid, SIGTERM);
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    std::this_thread::sleep_for(10ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

template <class T>
T must(core::Result<T> r) {
  if (!r) throw std::runtime_error(r.error().message);
  return std::move(r).value();
}

/// Samples of T taken from `reader` within `timeout` that satisfy pred.
template <class T, class Pred>
bool waitFor(const dds::Reader<T>& reader, Pred pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  bool seen = false;
  while (!seen && std::chrono::steady_clock::now() < end) {
    (void)reader.take([&](const T& m, const dds::SampleInfo&) { seen = seen || pred(m); });
    std::this_thread::sleep_for(10ms);
  }
  return seen;
}

class BadTopics : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pecman-bad-topics-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    auto opts = must(dds::testing::testParticipantOptions());
    domain_ = must(dds::testing::testDomainId());
    pp_.emplace(must(dds::Participant::create(opts)));
  }
  void TearDown() override {
    if (pid_ > 0 && alive(pid_)) terminate(pid_);
    if (HasFailure()) std::printf("--- process log\n%s\n", slurp(dir_ / "log.txt").c_str());
    fs::remove_all(dir_);
  }
  msg::Header header(const std::string& frame) const { return msg::Header{msg::RosTime{1, 0}, frame}; }

  fs::path dir_;
  std::uint32_t domain_ = 0;
  std::optional<dds::Participant> pp_;
  pid_t pid_ = -1;
};

TEST_F(BadTopics, WorldSurvivesBadCmdVelAndStillDrives) {
  const fs::path cfg = dir_ / "world.yaml";
  std::ofstream(cfg) << "world: {scenario: office, seed: 4}\npedestrians: {count: 0}\n"
                        "robots:\n  - name: robot1\n    drive: cmd_vel\n";
  pid_ = spawnLogged({PECMAN_WORLD_EXE, "--config", cfg.string(), "--domain", std::to_string(domain_), "--quiet"},
               (dir_ / "log.txt").string());
  ASSERT_GT(pid_, 0);
  auto cmd = must(dds::Writer<msg::idl::Twist>::create(*pp_, "/robot1/cmd_vel", dds::qos::defaults()));
  auto pose = must(dds::Reader<msg::idl::PoseStamped>::create(*pp_, "/robot1/tracked_pose", dds::qos::defaults()));
  ASSERT_TRUE(waitFor(pose, [](const auto&) { return true; }, 20s)) << "no pose from pecman-world";

  for (const double bad : {kNan, kInf, -kInf, 1e300, -1e300}) {
    auto s = must(msg::toTwistMsg(core::Twist2{0.0, 0.0}));
    s->linear.x = bad;
    s->angular.z = bad;
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(cmd.write(s).ok());
    std::this_thread::sleep_for(20ms);
  }
  std::this_thread::sleep_for(300ms);
  ASSERT_TRUE(alive(pid_)) << "pecman-world exited on bad cmd_vel";
  double x0 = kNan, y0 = kNan;
  ASSERT_TRUE(waitFor(pose, [&](const msg::idl::PoseStamped& m) {
    x0 = m.pose.position.x;
    y0 = m.pose.position.y;
    return std::isfinite(x0) && std::isfinite(y0);
  }, 5s)) << "pose not finite after bad cmd_vel";

  // A good command still drives the robot.
  const auto good = must(msg::toTwistMsg(core::Twist2{0.5, 0.0}));
  bool moved = false;
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (!moved && std::chrono::steady_clock::now() < end) {
    ASSERT_TRUE(cmd.write(good).ok());
    moved = waitFor(pose, [&](const msg::idl::PoseStamped& m) {
      return std::hypot(m.pose.position.x - x0, m.pose.position.y - y0) > 0.05;
    }, 100ms);
  }
  EXPECT_TRUE(moved) << "a good cmd_vel after bad ones did not move the robot";
  EXPECT_EQ(terminate(pid_), 0);
  pid_ = -1;
}

TEST_F(BadTopics, OnboardSurvivesBadSamplesOnEveryTopic) {
  std::string yaml = slurp(fs::path(PECMAN_SOURCE_DIR) / "config/onboard.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  replace("bus: socketcan:can0", "bus: unix:" + (dir_ / "can").string());
  replace("  # domain_id: 0", "  domain_id: " + std::to_string(domain_));
  replace("realtime: auto", "realtime: off");
  const fs::path cfg = dir_ / "onboard.yaml";
  std::ofstream(cfg) << yaml;
  pid_ = spawnLogged({PECMAN_ONBOARD_EXE, "--config", cfg.string()}, (dir_ / "log.txt").string());
  ASSERT_GT(pid_, 0);
  auto beat = must(dds::Reader<msg::idl::Heartbeat>::create(*pp_, "/robot1/heartbeat", dds::qos::heartbeat()));
  ASSERT_TRUE(waitFor(beat, [](const auto&) { return true; }, 20s)) << "no heartbeat from pecman-onboard";

  auto plan = must(dds::Writer<msg::idl::Path>::create(*pp_, "/robot1/plan", dds::qos::plan()));
  auto pose = must(dds::Writer<msg::idl::PoseStamped>::create(*pp_, "/robot1/tracked_pose", dds::qos::defaults()));
  auto coord = must(dds::Writer<msg::idl::CoordCommand>::create(*pp_, "/robot1/coord", dds::qos::coordCommand()));
  auto central = must(dds::Writer<msg::idl::Heartbeat>::create(*pp_, "/central/heartbeat", dds::qos::heartbeat()));
  std::this_thread::sleep_for(1s);  // discovery
  const std::vector<core::Vec2> pts{{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
  for (int round = 0; round < 5; ++round) {
    auto p = must(msg::toPathMsg(pts, header("robot1/map")));
    p->poses._buffer[1].pose.position.x = kNan;
    ASSERT_TRUE(plan.write(p).ok());
    auto wrong = must(msg::toPathMsg(pts, header("robot9/map")));
    ASSERT_TRUE(plan.write(wrong).ok());
    std::vector<core::Vec2> huge(5000, core::Vec2(1.0, 1.0));  // > follower.path_capacity 4096
    ASSERT_TRUE(plan.write(must(msg::toPathMsg(huge, header("robot1/map")))).ok());
    auto q = must(msg::toPoseStampedMsg(core::Pose2{1.0, 1.0, 0.0}, header("robot1/map")));
    q->pose.position.y = 1e300;
    ASSERT_TRUE(pose.write(q).ok());
    auto z = must(msg::toPoseStampedMsg(core::Pose2{1.0, 1.0, 0.0}, header("robot1/map")));
    z->pose.orientation = msg::idl::Quaternion{0.0, 0.0, 0.0, 0.0};
    ASSERT_TRUE(pose.write(z).ok());
    auto c = must(msg::toCoordCommandMsg(msg::RobotCommand{"robot1", core::CoordCommand{}}, header("robot1/map")));
    c->mode = 200;
    c->max_speed = kNan;
    ASSERT_TRUE(coord.write(c).ok());
    auto h = must(msg::toHeartbeatMsg(msg::Heartbeat{"central", 1, msg::HeartbeatState::kOk}, header("")));
    h->state = 250;
    ASSERT_TRUE(central.write(h).ok());
    std::this_thread::sleep_for(50ms);
  }
  std::this_thread::sleep_for(500ms);
  ASSERT_TRUE(alive(pid_)) << "pecman-onboard exited on bad samples";
  EXPECT_TRUE(waitFor(beat, [](const auto&) { return true; }, 5s)) << "no heartbeat after the bad samples";
  const std::string log = slurp(dir_ / "log.txt");
  EXPECT_NE(log.find("/robot1/plan rejected"), std::string::npos) << "bad plans were not reported";
  EXPECT_NE(log.find("/robot1/tracked_pose rejected"), std::string::npos) << "bad poses were not reported";
  EXPECT_NE(log.find("/robot1/coord rejected"), std::string::npos) << "bad coord commands were not reported";
  EXPECT_EQ(terminate(pid_), 0);
  pid_ = -1;
  // The exit stats count every rejection (the log lines are rate-limited).
  const std::string final_log = slurp(dir_ / "log.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(final_log, m, std::regex("stats rejected plans=([0-9]+) poses=([0-9]+) coord=([0-9]+)")))
      << "no rejection counts in the exit stats";
  EXPECT_GE(std::stoull(m[1]), 2u) << "plans";  // reliable, depth 1: not every one is taken
  EXPECT_GE(std::stoull(m[2]), 2u) << "poses";
  EXPECT_GE(std::stoull(m[3]), 1u) << "coord";
}

}  // namespace
}  // namespace pecman
