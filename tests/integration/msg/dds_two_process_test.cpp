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
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "shared/msg/convert_nav.hpp"
#include "shared/msg/limits.hpp"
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

std::string shippedConfig() {
  std::ifstream in(std::string(PECMAN_SOURCE_DIR) + "/config/dds/cyclonedds-loopback.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::regex kMaxSampleSize("<MaxSampleSize>([0-9]+)KiB</MaxSampleSize>");

// The largest legitimate samples, from the wire limits (XCDR1, the 4-byte
// encapsulation included; every string at max_string_length).
TEST(DdsMaxSampleSize, ShippedCapIsJustAboveTheLargestLegitimateSample) {
  const std::string xml = shippedConfig();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(xml, m, kMaxSampleSize)) << "config/dds/cyclonedds-loopback.xml: no MaxSampleSize";
  const std::uint64_t cap = std::stoull(m[1]) * 1024;
  const msg::DecodeLimits lim;
  const std::uint64_t str = 4 + lim.max_string_length + 1;  // length, chars, NUL
  const std::uint64_t header = 8 + str + 3;                 // stamp, frame_id, padding
  const std::uint64_t pose_stamped = header + 7 + 7 * 8;    // padding to 8, position + orientation
  const std::uint64_t path = 4 + header + 4 + lim.max_path_poses * pose_stamped;
  const std::uint64_t grid = 4 + header + 8 + 3 * 4 + 4 + 7 * 8 + 4 + lim.max_grid_cells;
  const std::uint64_t largest = std::max(path, grid);
  EXPECT_GE(cap, largest) << "a legitimate sample would be dropped";
  EXPECT_LE(cap, largest + (std::uint64_t{1} << 20)) << "the cap is not tight (1 MiB headroom at most)";
}

/// Writes `xml` to a file under /tmp and returns its file:// URI.
std::string writeConfig(const std::string& xml, const std::string& tag) {
  const std::string path = "/tmp/pecman-maxsample-" + std::to_string(::getpid()) + "-" + tag + ".xml";
  std::ofstream(path) << xml;
  return "file://" + path;
}

std::vector<core::Vec2> line(std::size_t n, double tag) {
  std::vector<core::Vec2> v(n, core::Vec2(tag, 0.0));
  for (std::size_t k = 0; k < n; ++k) v[k].y() = static_cast<double>(k) * 0.01;
  return v;
}

/// Starts an echo peer whose Cyclone config is `uri`, writes a small, a big
/// (`big` poses) and a small Path to it, and returns the pose counts echoed
/// back until the second small one arrived (or the time-out).
std::vector<std::size_t> echoPaths(const dds::Participant& pp, std::uint32_t domain, const std::string& uri,
                                   std::size_t big) {
  ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  const std::string d = std::to_string(domain);
  const char* argv[] = {PECMAN_DDS_ECHO_PEER, "--domain", d.c_str(), nullptr};
  pid_t pid = 0;
  std::vector<std::size_t> got;
  if (::posix_spawn(&pid, PECMAN_DDS_ECHO_PEER, nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) {
    ADD_FAILURE() << "posix_spawn";
    return got;
  }
  ChildGuard guard{pid};
  auto w = dds::Writer<idl::Path>::create(pp, "/in/plan", dds::qos::plan());
  auto r = dds::Reader<idl::Path>::create(pp, "/out/plan", dds::qos::plan());
  auto stop = dds::Writer<msg::idl::Bool>::create(pp, "/ctl/stop", dds::qos::defaults());
  if (!w || !r || !stop || !w->waitForReaders(1, kMatchTimeout).ok() || !r->waitForWriters(1, kMatchTimeout).ok()) {
    ADD_FAILURE() << "endpoints did not match";
    return got;
  }
  const msg::Header h{msg::RosTime{1, 0}, "robot1/map"};
  bool last = false;
  const std::pair<std::size_t, double> steps[] = {{3, 1.0}, {big, 2.0}, {3, 3.0}};
  for (const auto& [n, tag] : steps) {
    auto s = msg::toPathMsg(line(n, tag), h);
    if (!s || !w->write(*s)) ADD_FAILURE() << "write " << n;
    const auto until = std::chrono::steady_clock::now() + kDataTimeout;
    bool echoed = false;
    while (!echoed && std::chrono::steady_clock::now() < until) {
      auto has = r->waitForData(200ms);
      if (!has || !*has) continue;
      (void)r->take([&](const idl::Path& p, const dds::SampleInfo&) {
        got.push_back(p.poses._length);
        echoed = p.poses._length > 0 && p.poses._buffer[0].pose.position.x == tag;
        last = last || (tag == 3.0 && echoed);
      });
    }
  }
  if (!last) ADD_FAILURE() << "the last small path did not come back";
  if (stop->waitForReaders(1, kMatchTimeout).ok()) (void)stop->write(*msg::toBoolMsg(true));
  guard.pid = 0;
  EXPECT_EQ(reap(pid, 20s), 0) << "echo peer did not stop cleanly";
  return got;
}

// Cyclone drops a sample above the receiving process's MaxSampleSize before
// the application sees it (and the reliable stream goes on); the same sample
// passes a peer with the shipped cap. The writer here has no cap.
TEST(DdsMaxSampleSize, ASampleAboveTheReceiversCapIsNeverDelivered) {
  auto opts = dds::testing::testParticipantOptions();
  ASSERT_TRUE(opts.ok()) << opts.error().message;
  const std::string shipped = shippedConfig();
  ASSERT_TRUE(std::regex_search(shipped, kMaxSampleSize));
  opts->config = writeConfig(std::regex_replace(shipped, kMaxSampleSize, ""), "writer");
  auto pp = dds::Participant::create(*opts);
  ASSERT_TRUE(pp.ok()) << pp.error().message;
  constexpr std::size_t kBig = 2000;  // ~176 KB serialised
  const auto with_shipped = echoPaths(*pp, *opts->domain_id, "file://" PECMAN_SOURCE_DIR "/config/dds/cyclonedds-loopback.xml", kBig);
  EXPECT_EQ(with_shipped, (std::vector<std::size_t>{3, kBig, 3}));
  const auto with_small =
      echoPaths(*pp, *opts->domain_id,
                writeConfig(std::regex_replace(shipped, kMaxSampleSize, "<MaxSampleSize>64KiB</MaxSampleSize>"), "peer"),
                kBig);
  EXPECT_EQ(with_small, (std::vector<std::size_t>{3, 3}));
}

}  // namespace
}  // namespace pecman::msgtest
