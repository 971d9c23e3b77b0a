// pecman-onboard end to end on the host: the real binary and
// pecman-motor-sim on a unix CAN bus, this test process as the rest of the
// system (onboard/app/probe: plan, poses from the simulated wheels, central
// heartbeats, map, scans, /estop; a listener on the bus). Each case checks
// the CAN traffic and /<robot>/estop_state: forward wheel speeds on a
// straight plan, the curvature on an arc, zero-velocity frames by each
// e-stop source's deadline, the latch after the source recovers, the reset.
// Timings are printed (HIL-METRIC style), never asserted beyond the
// functional deadline + slack.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "onboard/app/probe/probe.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/support/process.hpp"

namespace pecman::onboard {
namespace {

using pecman::test_support::waitExit;
using pecman::test_support::slurp;
using pecman::test_support::spawnLogged;

namespace fs = std::filesystem;

class OnboardIntegration : public ::testing::Test {
 protected:
  void SetUp() override {
    auto id = dds::testing::testDomainId();
    ASSERT_TRUE(id.ok()) << id.error().message;
    domain_ = *id;
    // Children inherit it: loopback only, even when run outside ctest.
    ::setenv("CYCLONEDDS_URI", dds::testing::loopbackConfigUri().c_str(), 0);
    dir_ = fs::temp_directory_path() / ("pecman-onboard-it-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (onboard_ > 0) {
      ::kill(onboard_, SIGKILL);
      waitExit(onboard_, 5);
    }
    if (sim_ > 0) {
      ::kill(sim_, SIGCONT);
      ::kill(sim_, SIGKILL);
      waitExit(sim_, 5);
    }
    if (HasFailure()) {
      std::printf("--- onboard.log\n%s--- motor_sim.log (tail)\n", slurp(dir_ / "onboard.log").c_str());
    }
    fs::remove_all(dir_);
  }

  // Writes the config (the shipped file + a unix bus + this test's domain).
  std::string writeConfig(const std::string& profile, const std::string& extra = "") {
    std::string yaml = slurp(std::string(PECMAN_SOURCE_DIR) + "/config/onboard.yaml");
    const auto replace = [&](const std::string& from, const std::string& to) {
      const auto at = yaml.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      yaml.replace(at, from.size(), to);
    };
    replace("bus: socketcan:can0", "bus: unix:" + (dir_ / "{robot}-can").string());
    replace("profile: pecman", "profile: " + profile);
    replace("  # domain_id: 0", "  domain_id: " + std::to_string(domain_));
    replace("realtime: auto", "realtime: off");
    yaml += extra;
    const std::string path = (dir_ / "onboard.yaml").string();
    std::ofstream(path) << yaml;
    return path;
  }

  // Starts the motor simulator and pecman-onboard, runs the probe scenario.
  probe::ProbeReport run(const std::string& scenario, const std::string& profile = "pecman",
                         const std::string& robot = "", double slack = 0.1) {
    const std::string cfg_path = writeConfig(profile);
    app::ConfigOverrides ov;
    if (!robot.empty()) ov.robot = robot;
    auto cfg = app::loadConfig(cfg_path, ov);
    EXPECT_TRUE(cfg.ok()) << (cfg.ok() ? "" : cfg.error().message);
    if (!cfg) return {};
    // --command-timeout 0.5: a motor simulator starved by a loaded CI host
    // would otherwise fire its 100 ms command watchdog (an ODrive axis error,
    // i.e. a motor fault e-stop); the onboard side is what these tests check.
    sim_ = spawnLogged({PECMAN_MOTOR_SIM_BIN, "--bus", cfg->can_bus, "--profile", profile,
                  "--command-timeout", "0.5"},
                 (dir_ / "motor_sim.log").string());
    EXPECT_GT(sim_, 0);
    probe::ProbeOptions o;
    o.cfg = *cfg;
    o.scenario = scenario;
    o.slack = slack;
    o.domain_id = domain_;
    o.motor_pid = sim_;
    o.repeat = 30;
    const std::string bus_dir = cfg->can_bus.substr(5);
    o.trigger_cmd = "touch '" + bus_dir + "/down'";
    o.recover_cmd = "rm -f '" + bus_dir + "/down'";
    o.log_file = (dir_ / "frames.log").string();
    // The probe listens before pecman-onboard's first frame (ODrive start-up).
    std::thread starter([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      std::vector<std::string> args{PECMAN_ONBOARD_BIN, "--config", cfg_path};
      if (!robot.empty()) args.insert(args.end(), {"--robot", robot});
      onboard_ = spawnLogged(args, (dir_ / "onboard.log").string());
    });
    probe::ProbeReport r = probe::runProbe(o);
    starter.join();
    for (const auto& [k, v] : r.metrics) {
      std::printf("HIL-METRIC %s=%.6g\n", k.c_str(), v);
      RecordProperty(k, std::to_string(v));
    }
    for (const auto& f : r.failures) ADD_FAILURE() << scenario << ": " << f;
    stopOnboard();
    return r;
  }

  void stopOnboard() {
    if (onboard_ <= 0) return;
    // Resident memory after the run (reported, not asserted).
    std::ifstream st("/proc/" + std::to_string(onboard_) + "/status");
    for (std::string line; std::getline(st, line);) {
      if (line.rfind("VmRSS:", 0) == 0 || line.rfind("VmHWM:", 0) == 0) {
        std::printf("HIL-METRIC onboard_%s_kb=%ld\n", line.substr(2, 3).c_str(), std::atol(line.c_str() + 6));
      }
    }
    ::kill(onboard_, SIGTERM);
    double took = 0.0;
    const int rc = waitExit(onboard_, 5.0, &took);
    EXPECT_EQ(rc, 0) << "pecman-onboard did not exit cleanly on SIGTERM";
    if (rc >= 0) onboard_ = -1;
    std::printf("HIL-METRIC onboard_shutdown_s=%.4f\n", took);
  }

  std::uint32_t domain_ = 0;
  fs::path dir_;
  pid_t sim_ = -1;
  pid_t onboard_ = -1;
};

TEST_F(OnboardIntegration, StraightPlanGivesForwardWheelSpeeds) { EXPECT_TRUE(run("drive-straight").ok); }
TEST_F(OnboardIntegration, CurvedPlanTurnsLeft) { EXPECT_TRUE(run("drive-curve").ok); }

TEST_F(OnboardIntegration, CentralHeartbeatLostStopsAndStaysLatched) {
  EXPECT_TRUE(run("central-lost").ok);
  const std::string log = slurp(dir_ / "onboard.log");
  EXPECT_NE(log.find("central heartbeat lost"), std::string::npos);
  EXPECT_NE(log.find("e-stop reset: done"), std::string::npos);
}

// Graded link loss: a gap shorter than central_grace stops without a latch
// and the robot drives again by itself.
TEST_F(OnboardIntegration, CentralHeartbeatGapStopsAndResumesByItself) {
  EXPECT_TRUE(run("central-gap").ok);
  const std::string log = slurp(dir_ / "onboard.log");
  EXPECT_NE(log.find("resumes by itself"), std::string::npos);
  EXPECT_EQ(log.find("E-STOP"), std::string::npos);
}

TEST_F(OnboardIntegration, ExternalEStopOverDdsAndReset) { EXPECT_TRUE(run("external").ok); }
// A stale plan stops without a latch; the next plan resumes the robot.
TEST_F(OnboardIntegration, StalePlanStopsAndResumesByItself) {
  EXPECT_TRUE(run("plan-stale").ok);
  const std::string log = slurp(dir_ / "onboard.log");
  EXPECT_NE(log.find("no fresh plan"), std::string::npos);
  EXPECT_EQ(log.find("E-STOP"), std::string::npos);
}
TEST_F(OnboardIntegration, PoseStale) { EXPECT_TRUE(run("pose-stale").ok); }
TEST_F(OnboardIntegration, PoseGapStopsAndResumesWithoutAReset) { EXPECT_TRUE(run("pose-gap").ok); }
// The motor-controller heartbeat is graded: silent beyond motor_grace
// latches, a shorter gap stops and resumes by itself.
TEST_F(OnboardIntegration, MotorControllerLost) { EXPECT_TRUE(run("motor-lost").ok); }
TEST_F(OnboardIntegration, MotorControllerGapStopsAndResumesByItself) {
  EXPECT_TRUE(run("motor-gap").ok);
  const std::string log = slurp(dir_ / "onboard.log");
  EXPECT_NE(log.find("motor controller heartbeat late"), std::string::npos);
  EXPECT_EQ(log.find("E-STOP"), std::string::npos);
}
TEST_F(OnboardIntegration, BusDown) { EXPECT_TRUE(run("bus-down").ok); }
// Stop zone: a stop that releases by itself when the zone clears (no latch).
TEST_F(OnboardIntegration, ScanPointsInStopZone) { EXPECT_TRUE(run("scan-zone").ok); }
TEST_F(OnboardIntegration, ObstaclesFromResidualClustering) { EXPECT_TRUE(run("obstacles").ok); }
TEST_F(OnboardIntegration, CoordHoldFleeFollow) { EXPECT_TRUE(run("coord").ok); }

TEST_F(OnboardIntegration, ODriveStartupSequenceAndDriving) { EXPECT_TRUE(run("odrive-startup", "odrive").ok); }
TEST_F(OnboardIntegration, ODriveCentralLost) { EXPECT_TRUE(run("central-lost", "odrive").ok); }

TEST_F(OnboardIntegration, RobotOverrideSelectsTopicsAndBus) {
  EXPECT_TRUE(run("drive-straight", "pecman", "robot3").ok);
  EXPECT_TRUE(fs::exists(dir_ / "robot3-can"));
  EXPECT_NE(slurp(dir_ / "onboard.log").find("robot robot3: topics /robot3/"), std::string::npos);
}

// systemd notify protocol: READY=1 once the control loop ticks, WATCHDOG=1
// every WATCHDOG_USEC/2 from it, STOPPING=1 on SIGTERM.
TEST_F(OnboardIntegration, SystemdReadyWatchdogStopping) {
  const std::string sock = (dir_ / "notify").string();
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", sock.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string cfg = writeConfig("pecman");
  onboard_ = spawnLogged({PECMAN_ONBOARD_BIN, "--config", cfg}, (dir_ / "onboard.log").string(),
                   {"NOTIFY_SOCKET=" + sock, "WATCHDOG_USEC=200000"});
  ASSERT_GT(onboard_, 0);
  std::vector<std::string> got;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(1500)) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char buf[256];
    const ssize_t n = ::recv(fd, buf, sizeof buf - 1, 0);
    if (n > 0) got.emplace_back(buf, static_cast<std::size_t>(n));
  }
  ::kill(onboard_, SIGTERM);
  EXPECT_EQ(waitExit(onboard_, 5.0), 0);
  onboard_ = -1;
  for (int i = 0; i < 10; ++i) {  // STOPPING=1 was sent before the exit
    char buf[256];
    const ssize_t n = ::recv(fd, buf, sizeof buf - 1, MSG_DONTWAIT);
    if (n <= 0) break;
    got.emplace_back(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front(), "READY=1");
  const auto watchdogs = std::count(got.begin(), got.end(), std::string("WATCHDOG=1"));
  EXPECT_GE(watchdogs, 5) << "keep-alives every 100 ms for ~1.5 s";
  EXPECT_EQ(got.back(), "STOPPING=1");
  std::printf("notifications: %zu (%ld WATCHDOG=1)\n", got.size(), static_cast<long>(watchdogs));
}

// Measurement, not a check: external e-stop -> zero-velocity frame, 30 cycles.
TEST_F(OnboardIntegration, ExternalEStopLatency) {
  const auto r = run("latency");
  EXPECT_TRUE(r.ok);
  const std::string log = slurp(dir_ / "onboard.log");
  const auto at = log.find("stats loop_lateness");
  if (at != std::string::npos) std::printf("%s\n", log.substr(at).c_str());
}

}  // namespace
}  // namespace pecman::onboard
