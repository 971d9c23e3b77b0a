// pecman-central exits cleanly within 1 s of SIGTERM / SIGINT. The test runs
// the real executable on this process's private DDS domain, waits until its
// heartbeat arrives (it is up and its threads are running), signals it and
// measures until waitpid returns.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "shared/msg/types.hpp"

namespace {

using namespace pecman;
using namespace std::chrono_literals;

std::string writeConfig(std::uint32_t domain) {
  char dir[] = "/tmp/pecman-fleet-shutdown-XXXXXX";
  if (mkdtemp(dir) == nullptr) return "";
  const std::string path = std::string(dir) + "/central.yaml";
  std::ofstream f(path);
  f << "dds: {domain_id: " << domain << "}\n"
    << "planning: {bounds: [0, 0, 30, 30], planner: {iterations: 3000}}\n"
    << "robots:\n";
  for (int i = 1; i <= 4; ++i) f << "  - {name: robot" << i << ", goal: [" << 5 * i << ", 20]}\n";
  return path;
}

pid_t spawn(const std::string& config) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl(PECMAN_CENTRAL_EXE, PECMAN_CENTRAL_EXE, "--config", config.c_str(), "--log-level", "warn",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

void expectStopsWithin1s(int signal_number) {
  auto domain = dds::testing::testDomainId();
  ASSERT_TRUE(domain.ok()) << domain.error().message;
  const std::string config = writeConfig(*domain);
  ASSERT_FALSE(config.empty());
  auto opts = dds::testing::testParticipantOptions();
  ASSERT_TRUE(opts.ok());
  auto pp = dds::Participant::create(*opts);
  ASSERT_TRUE(pp.ok()) << pp.error().message;
  auto hb = dds::Reader<msg::idl::Heartbeat>::create(*pp, "/central/heartbeat", dds::qos::heartbeat());
  ASSERT_TRUE(hb.ok()) << hb.error().message;

  const pid_t pid = spawn(config);
  ASSERT_GT(pid, 0);
  // Up: its heartbeat arrives (heartbeats are best effort: wait for one).
  bool up = false;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!up && std::chrono::steady_clock::now() < deadline) {
    auto d = hb->waitForData(1s);
    ASSERT_TRUE(d.ok());
    up = *d;
  }
  ASSERT_TRUE(up) << "pecman-central never sent a heartbeat";
  std::this_thread::sleep_for(300ms);  // let the planner threads settle into their cycles
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(pid, signal_number), 0);
  int status = 0;
  // waitpid blocks; the ctest timeout catches a hang.
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_LT(s, 1.0) << "took " << s << " s to stop";
  std::remove(config.c_str());
}

TEST(FleetShutdown, SigtermStopsWithinOneSecond) { expectStopsWithin1s(SIGTERM); }
TEST(FleetShutdown, SigintStopsWithinOneSecond) { expectStopsWithin1s(SIGINT); }

TEST(FleetShutdown, BadConfigExitsWithCode2AndNamesTheKey) {
  char path[] = "/tmp/pecman-fleet-badcfg-XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string text = "robots:\n  - {name: robot1, transform: {x: 0, y: 0, yaw: north}}\n";
  ASSERT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fd);
  const std::string cmd = std::string(PECMAN_CENTRAL_EXE) + " --config " + path + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, p)) out += buf;
  const int rc = pclose(p);
  std::remove(path);
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(out.find("robots[0].transform.yaw"), std::string::npos) << out;
}

}  // namespace
