// The real pecman-onboard with pecman-motor-sim on a unix CAN bus, the
// in-process probe (onboard/app/probe) playing the rest of the system.
// DDS Security: pecman-onboard has identity robot1, the probe "probe"
// (central + world rights). Secured, the robot drives its plan; a probe
// without credentials cannot make it move (no plan, no heartbeat gets
// through) and reads no /robot1/estop_state.
// Motor-controller fault: SIGUSR1 puts pecman-motor-sim into fault; the
// onboard must send zero velocity within two control periods, report
// MOTOR_FAULT in /robot1/estop_state, stay latched, and drive again after a
// reset (whose ClearFaults command clears the simulated fault).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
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

const fs::path kPki = fs::path(PECMAN_FAULTS_BINARY_DIR) / "pki";

class OnboardFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string cmd = "flock '" + kPki.string() + ".lock' '" + PECMAN_SOURCE_DIR + "/tools/pecman' pki --out '" +
                            kPki.string() + "' --robots robot1,robot2 --domains 20-101 --tester probe > '" +
                            kPki.string() + "-onboard.log' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(kPki.string() + "-onboard.log");
  }
  void SetUp() override {
    auto id = dds::testing::testDomainId();
    ASSERT_TRUE(id.ok()) << id.error().message;
    domain_ = *id;
    ::setenv("CYCLONEDDS_URI", dds::testing::loopbackConfigUri().c_str(), 0);
    dir_ = fs::temp_directory_path() / ("pecman-secured-onboard-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (pid_t* p : {&onboard_, &sim_}) {
      if (*p > 0) {
        ::kill(*p, SIGKILL);
        waitExit(*p, 5);
      }
    }
    if (HasFailure()) std::printf("--- onboard.log\n%s", slurp(dir_ / "onboard.log").c_str());
    fs::remove_all(dir_);
  }

  // The shipped onboard.yaml + unix bus + test domain + dds.security (relative
  // to the config file's directory, as a deployment would write it).
  std::string writeConfig(bool secured, const std::string& profile) {
    std::string yaml = slurp(std::string(PECMAN_SOURCE_DIR) + "/config/onboard.yaml");
    const auto replace = [&](const std::string& from, const std::string& to) {
      const auto at = yaml.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) yaml.replace(at, from.size(), to);
    };
    replace("bus: socketcan:can0", "bus: unix:" + (dir_ / "{robot}-can").string());
    replace("  # domain_id: 0", "  domain_id: " + std::to_string(domain_) +
                                  (secured ? "\n  security:\n    enclave: pki/enclaves/{robot}" : ""));
    replace("profile: pecman", "profile: " + profile);
    replace("realtime: auto", "realtime: off");
    fs::create_directory_symlink(kPki, dir_ / "pki");
    const std::string path = (dir_ / "onboard.yaml").string();
    std::ofstream(path) << yaml;
    return path;
  }

  // Runs a probe scenario; probe_enclave "" = no security for the probe.
  probe::ProbeReport run(bool secured, const std::string& probe_enclave, const std::string& scenario,
                         double start_timeout, const std::string& profile = "pecman") {
    const std::string cfg_path = writeConfig(secured, profile);
    auto cfg = app::loadConfig(cfg_path);
    EXPECT_TRUE(cfg.ok()) << (cfg.ok() ? "" : cfg.error().message);
    if (!cfg) return {};
    EXPECT_EQ(cfg->dds_security.has_value(), secured);
    sim_ = spawnLogged({PECMAN_MOTOR_SIM_BIN, "--bus", cfg->can_bus, "--profile", profile, "--command-timeout", "0.5",
                  "--signal-fault", "overtemperature"},
                 (dir_ / "motor_sim.log").string());
    probe::ProbeOptions o;
    o.cfg = *cfg;
    o.cfg.dds_security.reset();
    if (!probe_enclave.empty()) {
      dds::SecurityFiles f;
      f.enclave = (kPki / "enclaves" / probe_enclave).string();
      o.cfg.dds_security = f;
    }
    o.scenario = scenario;
    // An ODrive axis reports its error only in its next heartbeat (every
    // 0.1 s), which the probe's deadline (trigger + two control periods)
    // does not include.
    o.slack = profile == "odrive" ? 0.25 : 0.1;
    o.trigger_cmd = "kill -USR1 " + std::to_string(sim_);
    o.domain_id = domain_;
    o.start_timeout = start_timeout;
    std::thread starter([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      onboard_ = spawnLogged({PECMAN_ONBOARD_BIN, "--config", cfg_path}, (dir_ / "onboard.log").string());
    });
    probe::ProbeReport r = probe::runProbe(o);
    starter.join();
    ::kill(onboard_, SIGTERM);
    EXPECT_EQ(waitExit(onboard_, 5.0), 0) << "pecman-onboard did not exit cleanly";
    onboard_ = -1;
    return r;
  }

  std::uint32_t domain_ = 0;
  fs::path dir_;
  pid_t sim_ = -1;
  pid_t onboard_ = -1;
};

TEST_F(OnboardFaults, SecuredDrivesThePlanFromASecuredCentral) {
  const probe::ProbeReport r = run(true, "probe", "drive-straight", 40.0);
  EXPECT_TRUE(r.ok);
  for (const auto& f : r.failures) ADD_FAILURE() << f;
}

TEST_F(OnboardFaults, SecuredUnsecuredPeerCannotMakeItDrive) {
  const probe::ProbeReport r = run(true, "", "drive-straight", 8.0);
  EXPECT_FALSE(r.ok) << "the robot drove on plans from a participant without credentials";
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures.front().find("did not start driving"), std::string::npos) << r.failures.front();
  EXPECT_NE(r.failures.front().find("estop_state: never received"), std::string::npos)
      << "an unsecured participant read /robot1/estop_state: " << r.failures.front();
}

TEST_F(OnboardFaults, MotorControllerFaultStopsReportsLatchesAndResets) {
  const probe::ProbeReport r = run(false, "", "motor-fault", 30.0);
  for (const auto& f : r.failures) ADD_FAILURE() << f;
  EXPECT_TRUE(r.ok);
  const std::string sim_log = slurp(dir_ / "motor_sim.log");
  EXPECT_NE(sim_log.find("fault injected: "), std::string::npos) << sim_log;
  EXPECT_NE(sim_log.find("faults cleared"), std::string::npos) << "the reset did not clear the controller's fault";
  EXPECT_NE(slurp(dir_ / "onboard.log").find("motor"), std::string::npos);
}

TEST_F(OnboardFaults, ODriveAxisErrorStopsReportsLatchesAndResets) {
  const probe::ProbeReport r = run(false, "", "motor-fault", 30.0, "odrive");
  for (const auto& f : r.failures) ADD_FAILURE() << f;
  EXPECT_TRUE(r.ok);
}

}  // namespace
}  // namespace pecman::onboard
