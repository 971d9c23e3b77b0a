// Every message type crosses a process boundary twice: this test writes it
// to the echo peer (a separate executable on the same test domain) and checks
// what comes back. The peer gets the domain id on its command line and the
// loopback config through the inherited CYCLONEDDS_URI.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/msg/message_cases.hpp"
#include "tests/integration/support/process.hpp"

extern char** environ;

namespace pecman::msgtest {
namespace {

using namespace std::chrono_literals;

/// Waits (poll on a pidfd, no sleeping) up to `timeout` for our child to exit
/// and returns its exit code; kills it by pid and returns -2 on a time-out.
int reap(pid_t pid, std::chrono::milliseconds timeout) {
  const int fd = test_support::pidfdOpen(pid);
  if (fd >= 0) {
    pollfd p{fd, POLLIN, 0};
    const int n = ::poll(&p, 1, static_cast<int>(timeout.count()));
    ::close(fd);
    if (n == 0) ::kill(pid, SIGKILL);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -3;
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) return -2;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Kills and reaps the child if the test stops early (a failed ASSERT).
struct ChildGuard {
  pid_t pid = 0;
  ~ChildGuard() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      int status = 0;
      ::waitpid(pid, &status, 0);
    }
  }
};

TEST(DdsTwoProcess, EveryMessageTypeThroughAnEchoProcess) {
  auto opts = dds::testing::testParticipantOptions();
  ASSERT_TRUE(opts.ok()) << opts.error().message;
  if (!opts->config.empty()) ::setenv("CYCLONEDDS_URI", opts->config.c_str(), 1);  // for the child
  auto pp = dds::Participant::create(*opts);
  ASSERT_TRUE(pp.ok()) << pp.error().message;

  const std::string domain = std::to_string(*opts->domain_id);
  const char* argv[] = {PECMAN_DDS_ECHO_PEER, "--domain", domain.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, PECMAN_DDS_ECHO_PEER, nullptr, nullptr, const_cast<char* const*>(argv), environ), 0);
  ChildGuard guard{pid};

  int types = 0;
  forEachMessageType([&]<class T>(const char* name, const dds::QosProfile& q) {
    SCOPED_TRACE(name);
    roundTrip<T>(*pp, *pp, std::string("/in/") + name, std::string("/out/") + name, q);
    ++types;
  });
  EXPECT_EQ(types, 19);

  auto stop = dds::Writer<msg::idl::Bool>::create(*pp, "/ctl/stop", dds::qos::defaults());
  ASSERT_TRUE(stop.ok());
  ASSERT_TRUE(stop->waitForReaders(1, kMatchTimeout).ok());
  ASSERT_TRUE(stop->write(*msg::toBoolMsg(true)).ok());
  guard.pid = 0;
  EXPECT_EQ(reap(pid, 20s), 0) << "echo peer did not stop cleanly";
}

}  // namespace
}  // namespace pecman::msgtest
